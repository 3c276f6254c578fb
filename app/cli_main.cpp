// redundancy-cli: all logic lives in redlab_cli (runCli), which the tests call directly.

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_app.h"
#include "cli/exit_codes.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  const int exitCode = redlab::cli::runCli(args, std::cout, std::cerr);
  // A report that never reached its reader (a full disk behind `> file`) is a failure too, as
  // for any Unix tool; std::cout writes through stdio, whose errno says why.
  errno = 0;
  std::cout.flush();
  if (!std::cout && exitCode == redlab::cli::kExitOk) {
    std::cerr << redlab::cli::kProgram << ": writing standard output failed"
              << (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()) << '\n';
    return redlab::cli::kExitWriteFailed;
  }
  return exitCode;
}
