// redundancy-cli: all logic lives in redlab_cli (runCli), which the tests call directly.

#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_app.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  return redlab::cli::runCli(args, std::cout, std::cerr);
}
