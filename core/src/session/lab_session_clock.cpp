// LabSession, the clock: one frame of the live loop (every arm's live step among moving
// obstacles, the status it leaves), real-time playback of a planned run, and the walls the
// obstacles bounce off.

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "redlab/session/lab_session.h"
#include "session_detail.h"

namespace redlab {

using session_detail::methodTitle;
using session_detail::microsSince;

std::string LabSession::setLiveOptions(const LiveStepOptions& options) {
  try {
    checkLiveStepOptions(options);
  } catch (const std::exception& error) {
    return error.what();
  }
  // K and the speed limit stay the scene's: they change by an edit, which undo records.
  liveOptions_ = liveStepOptions(scenario().live, options);
  changes_ |= kSceneChanged;
  return {};
}

std::string LabSession::holdJoint(int joint) {
  if (joint < 0 || joint >= model().dof())
    return "joint " + std::to_string(joint + 1) + ": no such joint";
  heldJoint_ = joint;
  return {};
}

void LabSession::step(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0)
    return;  // a frame of no time (or of nonsense) changes nothing
  try {
    if (mode() == RunMode::Rates) {
      refreshDerived();
      changes_ |= kFrameChanged;
      return;
    }
    if (mode() == RunMode::Live) {
      liveFrame(dt);
      return;
    }
    if (!trajectory())
      return;
    // Real-time playback: the timeline advances dt of the run's time per frame.
    const int next = run_.advance(dt, scenario().plan.period / scenario().plan.intervals);
    showSample(next);
    if (next >= trajectory()->size() - 1)
      setRunning(false);
  } catch (const std::exception& error) {
    // Nothing in a frame should throw for a scene that passed its edits' checks; if something
    // does, the clock stops and the status line says what, instead of the program ending.
    setRunning(false);
    setStatus(std::string("The frame failed and the clock was stopped: ") + error.what(), true);
  }
}

void LabSession::liveFrame(double dt) {
  if (anyObstacleMoving()) {
    // Box2D moves the obstacles; every arm's avoidance task sees where they are and how fast
    // they go at its next evaluation (Eq. 2.106). Nothing is rebuilt.
    motion_->step(scene_.scenario.obstacles, dt);
  }
  LiveStepOptions options = liveOptions_;
  options.timeStep = dt;
  const auto start = std::chrono::steady_clock::now();
  try {
    liveStep(scenario().problem, obstacles(), resolver_, options, scene_.target, scene_.posture,
             lastStep_, heldJoint_);
  } catch (const std::invalid_argument& error) {
    // Sizes that do not fit the method (e.g. the augmented method without n - m task rows).
    lastStep_.status = SolveStatus::InvalidInput;
    lastStep_.message = error.what();
  }
  timing_.solverMicros = microsSince(start);
  liveTime_ += dt;
  liveStatus(stuck_.update(lastStep_, liveTime_));
  refreshDerived();
  compare_.liveFrame(model(), obstacles(), options, scene_.target, heldJoint_, liveTime_,
                     scene_.posture, lastStep_, collisions_, timing_.solverMicros, checker_);
  trace_.append(liveTime_, scene_.posture, lastStep_);
  changes_ |= kFrameChanged;
}

void LabSession::liveStatus(bool stuck) {
  if (!lastStep_.ok()) {
    std::string message = methodTitle(settings()) + ": " + lastStep_.message +
                          " (the posture is kept)" + augmentedRowsHint();
    if (!statusSays(message))
      setStatus(std::move(message), true);
  } else if (jointsOutsideLimits(model(), scene_.posture) > 0) {
    std::string message = outsideRangeMessage();
    if (!statusSays(message))
      setStatus(std::move(message), true);
  } else if (stuck) {
    // Written when the arm comes to rest and once a second after, not every frame.
    if (stuck_.reportDue(liveTime_)) {
      std::string message = stuckMessage();
      if (!statusSays(message))
        setStatus(std::move(message), true);
    }
  } else if (statusIsError_) {
    setStatus(std::string(), false);
  }
}

void LabSession::rebuildWalls() {
  // Walls for moving obstacles: a square half again as wide as the arm's reach.
  double reach = std::max(0.5, model().totalLength());
  for (const Joint& joint : model().joints)
    if (joint.type == JointType::Prismatic && joint.limits && std::isfinite(joint.limits->upper))
      reach += std::max(0.0, joint.limits->upper);
  const double half = 1.5 * reach + 0.5;
  motion_ = std::make_unique<ObstacleMotion>(Eigen::Vector2d::Constant(-half),
                                             Eigen::Vector2d::Constant(half));
}

bool LabSession::anyObstacleMoving() const {
  for (const Obstacle& obstacle : obstacles())
    if (obstacle.velocity.squaredNorm() > 0.0)
      return true;
  return false;
}

}  // namespace redlab
