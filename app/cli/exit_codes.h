#pragma once
/// \file
/// The exit codes of redundancy-cli, so scripts can tell a typing mistake from a posture at
/// which the chosen method has no answer, and an unreadable answer from a wrong one.

namespace redlab::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< A bug: an exception the command did not expect.
  /// An output file could not be written (the disk is full, the device failed); stderr names
  /// the cause, and a file that was there is left as it was.
  kExitWriteFailed = 1,
  kExitBadInput = 2,      ///< The command line is wrong; nothing was computed.
  kExitMethodFailed = 3,  ///< The input is fine but the method fails at this posture.
  kExitWrongAnswer = 4,   ///< `check`: the answer was read and is wrong.
};

/// The exit status of a run stopped by `signal` (Ctrl+C's SIGINT, SIGTERM): 128 + its number,
/// 130 and 143, as the shell reports a process that the signal ended.
constexpr int exitCodeForSignal(int signal) {
  return 128 + signal;
}

}  // namespace redlab::cli
