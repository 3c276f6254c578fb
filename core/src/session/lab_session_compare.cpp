// LabSession, compare mode: the ghost arms of the scenario's variants, their live steps and
// running figures, and their postures at the trajectory cursor.

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"
#include "session_detail.h"

namespace redlab {

using session_detail::microsSince;
using session_detail::traceCapacity;

std::vector<ComparisonFigures> LabSession::comparison() const {
  std::vector<ComparisonFigures> rows;
  if (ghosts_.empty())
    return rows;
  rows.push_back(mainFigures_);
  rows.front().label = std::string("scene: ") + methodInfo(settings().method).key;
  for (const GhostArm& ghost : ghosts_)
    rows.push_back(ghost.figures);
  return rows;
}

void LabSession::rebuildGhosts(bool keepPostures) {
  std::vector<GhostArm> rebuilt;
  std::vector<bool> traceTaken(ghosts_.size(), false);
  const std::vector<ScenarioVariant>& variants = scenario().variants;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const ScenarioVariant& variant = variants[i];
    GhostArm ghost;
    ghost.label = variant.label;
    ghost.figures.label = variant.label;
    ghost.posture = scene_.posture;
    ghost.trace = LiveTrace(kTraceSeconds, traceCapacity(liveOptions_.timeStep));
    try {
      ghost.problem = variantProblem(scenario(), variant);
      ghost.problem.settings = withDiagnostics(ghost.problem.settings);
      ghost.resolver.setSettings(ghost.problem.settings);
    } catch (const std::exception& error) {
      // The ghost stays, without a method it can run, and its row says why.
      ghost.figures.failed = true;
      ghost.figures.message = error.what();
    }
    if (keepPostures && i < ghosts_.size() && ghosts_[i].posture.size() == scene_.posture.size()) {
      ghost.posture = ghosts_[i].posture;
      ghost.figures = ghosts_[i].figures;
    }
    // The trace goes on through a restart, as the scene's own does, also when the variant
    // moved up a place (one before it was removed); a variant that was not there (an undo,
    // another scene) starts its own.
    for (std::size_t j = 0; j < ghosts_.size(); ++j) {
      if (!traceTaken[j] && ghosts_[j].label == ghost.label) {
        ghost.trace = std::move(ghosts_[j].trace);
        traceTaken[j] = true;
        break;
      }
    }
    rebuilt.push_back(std::move(ghost));
  }
  ghosts_ = std::move(rebuilt);
  if (!keepPostures) {
    // Every arm starts again from the live posture: until a frame has run, each row's error
    // is the distance the status line shows, and no clearance has been measured ("–").
    mainFigures_ = ComparisonFigures{};
    startFigures(mainFigures_, scene_.posture);
    for (GhostArm& ghost : ghosts_)
      startFigures(ghost.figures, ghost.posture);
    liveFrames_ = 0;
  }
  changes_ |= kComparisonChanged;
}

void LabSession::startFigures(ComparisonFigures& figures, const Eigen::VectorXd& q) {
  forwardKinematics(model(), q, TaskSpace::Position, figuresX_);
  figures.finalError = (scene_.target.head<2>() - figuresX_.head<2>()).norm();
  figures.smallestClearance = std::numeric_limits<double>::infinity();
}

void LabSession::accumulateFigures(ComparisonFigures& figures, const Eigen::VectorXd& q,
                                   const LiveStepResult& step, const CollisionReport& collisions,
                                   double micros) {
  if (step.x.size() >= 2) {
    forwardKinematics(model(), q, TaskSpace::Position, figuresX_);
    figures.finalError = (scene_.target.head<2>() - figuresX_.head<2>()).norm();
  }
  if (step.jointRates.size() > 0)
    figures.largestJointRate =
        std::max(figures.largestJointRate, step.jointRates.cwiseAbs().maxCoeff());
  figures.smallestClearance = std::min(figures.smallestClearance, collisions.minClearance);
  figures.limitViolations += jointsOutsideLimits(model(), q) > 0 ? 1 : 0;
  figures.collidingSteps += collisions.anyOverlap ? 1 : 0;
  // A running mean of the solve time per frame (reported in ms like a run's).
  figures.solveMillis += (1e-3 * micros - figures.solveMillis) / std::max(1, liveFrames_);
  figures.failed = !step.ok();
  figures.message = step.message;
}

void LabSession::stepGhosts(const LiveStepOptions& options) {
  for (GhostArm& ghost : ghosts_) {
    const auto start = std::chrono::steady_clock::now();
    try {
      liveStep(ghost.problem, obstacles(), ghost.resolver, options, scene_.target, ghost.posture,
               ghost.step, heldJoint_);
    } catch (const std::invalid_argument& error) {
      ghost.step.status = SolveStatus::InvalidInput;
      ghost.step.message = error.what();
    }
    const double micros = microsSince(start);
    checker_.check(model(), ghost.posture, obstacles(), ghost.collisions);
    accumulateFigures(ghost.figures, ghost.posture, ghost.step, ghost.collisions, micros);
    // A failed step records nothing (its rates are not the arm's), but the window still moves.
    if (ghost.step.ok())
      ghost.trace.append(liveTime_, ghost.posture, ghost.step);
    else
      ghost.trace.dropBefore(liveTime_);
  }
}

void LabSession::showGhostsAtCursor() {
  for (GhostArm& ghost : ghosts_) {
    if (!ghost.run || ghost.run->size() == 0)
      continue;
    ghost.posture = ghost.run->history.q().col(std::min(cursor_, ghost.run->size() - 1));
    checker_.check(model(), ghost.posture, obstacles(), ghost.collisions);
  }
}

}  // namespace redlab
