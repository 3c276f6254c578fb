#pragma once
/// \file
/// The whole redundancy-cli program as a function, so tests run it without a process.

#include <ostream>
#include <string>
#include <vector>

namespace redlab::cli {

/// The program's name, as messages and the help print it.
inline constexpr const char* kProgram = "redundancy-cli";

/// Runs redundancy-cli with `args` (the arguments after the program name). Results go to
/// `out`; problems go to `err` as one line each. Returns the exit code (see exit_codes.h):
/// 0 ok (also for --help), 2 bad input, 3 the method failed at this posture, 1 internal
/// error. Never throws.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace redlab::cli
