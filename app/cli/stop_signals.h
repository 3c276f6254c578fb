#pragma once
/// \file
/// Ctrl+C (SIGINT), SIGTERM and SIGHUP (the terminal closed) as a request to stop a long run
/// cleanly.
///
/// The handler only stores the signal's number in a volatile std::sig_atomic_t, which a
/// handler may always do (C++17 [support.signal]); the run polls it once per step through the
/// trajectory's own cancel hook (TrajectoryRecording::onStep returning false, which the app's
/// background planning uses with its atomic flag). The handler is one-shot (SA_RESETHAND): a
/// second Ctrl+C ends the process at once, should a stop ever wait on something slow.

#include <csignal>

namespace redlab::cli {

/// Installs the handler for its lifetime and restores the previous ones after; nested or
/// concurrent guards (tests run commands on threads) share one installation.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  /// The number of the signal that asked to stop, 0 while none did.
  static const volatile std::sig_atomic_t* flag();
};

/// "SIGINT", "SIGTERM", "SIGHUP", or "a signal" for any other.
const char* signalName(int signal);

}  // namespace redlab::cli
