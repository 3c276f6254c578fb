#pragma once
/// \file
/// The exit codes of redundancy-cli, so scripts can tell a typing mistake from a posture at
/// which the chosen method has no answer, and an unreadable answer from a wrong one.

namespace redlab::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< A bug: an exception the command did not expect.
  kExitBadInput = 2,       ///< The command line is wrong; nothing was computed.
  kExitMethodFailed = 3,   ///< The input is fine but the method fails at this posture.
  kExitWrongAnswer = 4,    ///< `check`: the answer was read and is wrong.
};

}  // namespace redlab::cli
