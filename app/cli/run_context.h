#pragma once
/// \file
/// What `run` takes from the process besides its command line: the clock, whether stderr is
/// a terminal, the free space of a file system and the flag a stop signal sets. The command
/// uses the process's own (processRunContext()); tests give theirs, so that the free-space
/// refusal needs no full disk and the estimate of a "long" run no ten-second wait.

#include <csignal>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "cli/run_progress.h"

namespace redlab::cli {

struct RunContext {
  /// Thresholds of the estimate and the progress line, and whether stderr is a terminal.
  RunProgressSettings progress{};
  /// The clock of the progress; RunProgress::Clock::now when empty.
  std::function<RunProgress::Clock::time_point()> now{};
  /// Bytes free to an unprivileged writer on the file system holding `directory`, or nothing
  /// when unknown; no free-space check when empty.
  std::function<std::optional<std::uintmax_t>(const std::string& directory)> freeBytes{};
  /// Polled once per step: the number of the signal that asked the run to stop, 0 while none
  /// did; never stops when null.
  const volatile std::sig_atomic_t* stopSignal{nullptr};
};

/// The process's context for a command writing its messages to `err`: the settings' default
/// thresholds, the terminal only when `err` is std::cerr and file descriptor 2 is a terminal,
/// statvfs(3) for the free space, and StopOnSignals::flag() (the caller installs the handler).
RunContext processRunContext(const std::ostream& err);

/// statvfs(3) of `directory`: f_bavail blocks of f_frsize bytes; nothing when it fails.
std::optional<std::uintmax_t> freeBytesOnFileSystem(const std::string& directory);

}  // namespace redlab::cli
