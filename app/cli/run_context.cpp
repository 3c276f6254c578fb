#include "cli/run_context.h"

#include <iostream>

#include <sys/statvfs.h>
#include <unistd.h>

#include "cli/stop_signals.h"

namespace redlab::cli {

std::optional<std::uintmax_t> freeBytesOnFileSystem(const std::string& directory) {
  struct statvfs space {};
  if (::statvfs(directory.c_str(), &space) != 0)
    return std::nullopt;
  return static_cast<std::uintmax_t>(space.f_bavail) * space.f_frsize;
}

RunContext processRunContext(const std::ostream& err) {
  RunContext context;
  // Only the process's own stderr can be the terminal; a stream a caller passes in is not.
  context.progress.terminal = &err == &std::cerr && ::isatty(STDERR_FILENO) == 1;
  context.freeBytes = freeBytesOnFileSystem;
  context.stopSignal = StopOnSignals::flag();
  return context;
}

}  // namespace redlab::cli
