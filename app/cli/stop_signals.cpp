#include "cli/stop_signals.h"

#include <cstddef>
#include <mutex>

#include <signal.h>

namespace redlab::cli {
namespace {

volatile std::sig_atomic_t gStopSignal = 0;

// Counts the live guards; the handlers are installed by the first and restored by the last.
std::mutex gMutex;
int gGuards = 0;
// Ctrl+C, kill's default, and the terminal closing: each asks the process to end, and each
// should leave no temporary file behind.
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr std::size_t kStopSignalCount = sizeof kStopSignals / sizeof *kStopSignals;
struct sigaction gPrevious[kStopSignalCount] {};

extern "C" void recordStopSignal(int signal) {
  gStopSignal = signal;
}

}  // namespace

StopOnSignals::StopOnSignals() {
  const std::lock_guard<std::mutex> lock(gMutex);
  if (gGuards++ > 0)
    return;
  gStopSignal = 0;
  struct sigaction action {};
  action.sa_handler = recordStopSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a read or write that the signal interrupts carries on; the run loop sees the
  // flag at its next step.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  for (std::size_t i = 0; i < kStopSignalCount; ++i)
    ::sigaction(kStopSignals[i], &action, &gPrevious[i]);
}

StopOnSignals::~StopOnSignals() {
  const std::lock_guard<std::mutex> lock(gMutex);
  if (--gGuards > 0)
    return;
  for (std::size_t i = 0; i < kStopSignalCount; ++i)
    ::sigaction(kStopSignals[i], &gPrevious[i], nullptr);
}

const volatile std::sig_atomic_t* StopOnSignals::flag() {
  return &gStopSignal;
}

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "a signal";
  }
}

}  // namespace redlab::cli
