// LabSession, the rates of the instant on screen: x-dot resolved at the posture in rates mode,
// and in trajectory mode the run's own step at the cursor resolved again.

#include <chrono>
#include <stdexcept>
#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_session.h"
#include "session_detail.h"

namespace redlab {

using session_detail::methodTitle;
using session_detail::microsSince;

void LabSession::resolveShownRates() {
  const auto start = std::chrono::steady_clock::now();
  lastStep_.x = forwardKinematics(model(), shownPosture_, scenario().problem.space);
  lastStep_.error = Eigen::VectorXd::Zero(lastStep_.x.size());
  lastStep_.plannedVelocity = scene_.taskRate;
  lastStep_.rateScale = 1.0;
  try {
    // wln's weights and the sns box at the posture shown, with no step length, as `rates`.
    if (methodInfo(settings().method).usesJointLimits) {
      resolver_.restartSteps();
      resolver_.beginStep(model(), shownPosture_, 0.0);
    }
    resolveRates(scenario().problem, obstacles(), resolver_, shownPosture_, scene_.taskRate,
                 lastStep_.rates);
    lastStep_.status = lastStep_.rates.resolution.status;
    lastStep_.message = lastStep_.rates.resolution.message;
  } catch (const std::invalid_argument& error) {
    lastStep_.status = SolveStatus::InvalidInput;
    lastStep_.message = error.what();
  }
  lastStep_.jointRates = lastStep_.ok() ? lastStep_.rates.resolution.jointRates
                                        : Eigen::VectorXd::Zero(shownPosture_.size());
  timing_.solverMicros = microsSince(start);
  const std::string message =
      lastStep_.ok() ? std::string()
                     : methodTitle(settings()) + ": " + lastStep_.message + augmentedRowsHint();
  if (!statusSays(message) && (!message.empty() || statusIsError_))
    setStatus(message, !message.empty());
}

const RateStep& LabSession::shownRates() const {
  return mode() == RunMode::Trajectory && trajectory() ? cursorRates_ : lastStep_.rates;
}

void LabSession::resolveCursorRates() {
  // The run's own step at this sample, evaluated again: the history keeps only the figures
  // of each step, and none at the last instant, where the tasks' weights are still those of
  // the final posture.
  const TrajectoryHistory& history = trajectory()->history;
  cursorRate_ = history.plannedVelocity().col(cursor());
  try {
    // wln and sns read the step: the run's own step at the cursor, not the last one solved.
    beginRecordedStep(resolver_, model(), history, cursor());
    resolveRates(scenario().problem, obstacles(), resolver_, shownPosture_, cursorRate_,
                 cursorRates_);
  } catch (const std::invalid_argument& error) {
    // Nothing of this sample is known, so no task may look active.
    cursorRates_.blocks.clear();
    cursorRates_.extra = TaskBlock{};
    cursorRates_.resolution.status = SolveStatus::InvalidInput;
    cursorRates_.resolution.message = error.what();
  }
}

}  // namespace redlab
