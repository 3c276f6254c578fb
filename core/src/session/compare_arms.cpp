// Compare mode: the ghost arms of the scenario's variants, their live steps and running
// figures, and their postures at the trajectory cursor.

#include "redlab/session/compare_arms.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_defaults.h"
#include "session_detail.h"

namespace redlab {

using session_detail::microsSince;

std::vector<ComparisonFigures> CompareArms::rows(const std::string& sceneMethodKey) const {
  std::vector<ComparisonFigures> rows;
  if (ghosts_.empty())
    return rows;
  rows.push_back(sceneFigures_);
  rows.front().label = "scene: " + sceneMethodKey;
  for (const GhostArm& ghost : ghosts_)
    rows.push_back(ghost.figures);
  return rows;
}

void CompareArms::rebuild(const Scenario& scenario, const Eigen::VectorXd& posture,
                          const Eigen::VectorXd& target, std::size_t traceSamples,
                          bool keepPostures) {
  std::vector<GhostArm> rebuilt;
  std::vector<bool> traceTaken(ghosts_.size(), false);
  const std::vector<ScenarioVariant>& variants = scenario.variants;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const ScenarioVariant& variant = variants[i];
    GhostArm ghost;
    ghost.label = variant.label;
    ghost.figures.label = variant.label;
    ghost.posture = posture;
    ghost.trace = LiveTrace(kTraceSeconds, traceSamples);
    try {
      ghost.problem = variantProblem(scenario, variant);
      ghost.problem.settings.computeSingularValues = true;  // for the readout, as the scene's
      ghost.resolver.setSettings(ghost.problem.settings);
    } catch (const std::exception& error) {
      // The ghost stays, without a method it can run, and its row says why.
      ghost.figures.failed = true;
      ghost.figures.message = error.what();
    }
    if (keepPostures && i < ghosts_.size() && ghosts_[i].posture.size() == posture.size()) {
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
  runRows_.clear();  // the rebuilt ghosts have no runs
  if (!keepPostures) {
    // Every arm starts again from the live posture: until a frame has run, each row's error
    // is the distance the status line shows, and no clearance has been measured ("–").
    const ArmModel& model = scenario.problem.model;
    sceneFigures_ = ComparisonFigures{};
    startFigures(model, target, sceneFigures_, posture);
    for (GhostArm& ghost : ghosts_)
      startFigures(model, target, ghost.figures, ghost.posture);
    liveFrames_ = 0;
  }
}

void CompareArms::startFigures(const ArmModel& model, const Eigen::VectorXd& target,
                               ComparisonFigures& figures, const Eigen::VectorXd& q) {
  forwardKinematics(model, q, TaskSpace::Position, x_);
  figures.finalError = (target.head<2>() - x_.head<2>()).norm();
  figures.smallestClearance = std::numeric_limits<double>::infinity();
}

void CompareArms::accumulateFigures(const ArmModel& model, const Eigen::VectorXd& target,
                                    ComparisonFigures& figures, const Eigen::VectorXd& q,
                                    const LiveStepResult& step, const CollisionReport& collisions,
                                    double micros) {
  if (step.x.size() >= 2) {
    forwardKinematics(model, q, TaskSpace::Position, x_);
    figures.finalError = (target.head<2>() - x_.head<2>()).norm();
  }
  if (step.jointRates.size() > 0)
    figures.largestJointRate =
        std::max(figures.largestJointRate, step.jointRates.cwiseAbs().maxCoeff());
  figures.smallestClearance = std::min(figures.smallestClearance, collisions.minClearance);
  figures.limitViolations += jointsOutsideLimits(model, q) > 0 ? 1 : 0;
  figures.collidingSteps += collisions.anyOverlap ? 1 : 0;
  // A running mean of the solve time per frame (reported in ms like a run's).
  figures.solveMillis += (1e-3 * micros - figures.solveMillis) / std::max(1, liveFrames_);
  figures.failed = !step.ok();
  figures.message = step.message;
}

void CompareArms::liveFrame(const ArmModel& model, const std::vector<Obstacle>& obstacles,
                            const LiveStepOptions& options, const Eigen::VectorXd& target,
                            int heldJoint, double liveTime, const Eigen::VectorXd& sceneQ,
                            const LiveStepResult& sceneStep, const CollisionReport& sceneCollisions,
                            double sceneMicros, CollisionChecker& checker) {
  ++liveFrames_;
  if (ghosts_.empty())
    return;
  accumulateFigures(model, target, sceneFigures_, sceneQ, sceneStep, sceneCollisions, sceneMicros);
  for (GhostArm& ghost : ghosts_) {
    const auto start = std::chrono::steady_clock::now();
    try {
      liveStep(ghost.problem, obstacles, ghost.resolver, options, target, ghost.posture, ghost.step,
               heldJoint);
    } catch (const std::invalid_argument& error) {
      ghost.step.status = SolveStatus::InvalidInput;
      ghost.step.message = error.what();
    }
    const double micros = microsSince(start);
    checker.check(model, ghost.posture, obstacles, ghost.collisions);
    accumulateFigures(model, target, ghost.figures, ghost.posture, ghost.step, ghost.collisions,
                      micros);
    // A failed step records nothing (its rates are not the arm's), but the window still moves.
    if (ghost.step.ok())
      ghost.trace.append(liveTime, ghost.posture, ghost.step);
    else
      ghost.trace.dropBefore(liveTime);
  }
}

bool CompareArms::installRuns(const std::vector<ComparisonFigures>& rows,
                              std::vector<TrajectoryResult>& variantRuns) {
  if (rows.size() != ghosts_.size() + 1 || variantRuns.size() != rows.size())
    return false;
  runRows_ = rows;
  sceneFigures_ = rows.front();
  for (std::size_t i = 0; i < ghosts_.size(); ++i) {
    ghosts_[i].figures = rows[i + 1];
    if (variantRuns[i + 1].size() > 0)
      ghosts_[i].run = std::move(variantRuns[i + 1]);
    else
      ghosts_[i].run.reset();
  }
  return true;
}

void CompareArms::showAtCursor(const ArmModel& model, const std::vector<Obstacle>& obstacles,
                               int cursor, CollisionChecker& checker) {
  for (GhostArm& ghost : ghosts_) {
    if (!ghost.run || ghost.run->size() == 0)
      continue;
    ghost.posture = ghost.run->history.q().col(std::min(cursor, ghost.run->size() - 1));
    checker.check(model, ghost.posture, obstacles, ghost.collisions);
  }
}

void CompareArms::restartLive(const ArmModel& model, const Eigen::VectorXd& posture,
                              const Eigen::VectorXd& target) {
  if (ghosts_.empty())
    return;
  sceneFigures_ = ComparisonFigures{};
  startFigures(model, target, sceneFigures_, posture);
  for (GhostArm& ghost : ghosts_) {
    const ComparisonFigures kept = ghost.figures;
    ghost.posture = posture;
    ghost.figures = ComparisonFigures{};
    ghost.figures.label = kept.label;
    // A variant without a problem it can run (rebuild() could not make one) keeps saying why.
    if (ghost.problem.model.dof() == 0) {
      ghost.figures.failed = kept.failed;
      ghost.figures.message = kept.message;
    }
    startFigures(model, target, ghost.figures, ghost.posture);
  }
  liveFrames_ = 0;
}

void CompareArms::showRunFigures() {
  if (runRows_.size() != ghosts_.size() + 1)
    return;
  sceneFigures_ = runRows_.front();
  for (std::size_t i = 0; i < ghosts_.size(); ++i)
    ghosts_[i].figures = runRows_[i + 1];
}

void CompareArms::clearTraces() {
  for (GhostArm& ghost : ghosts_)
    ghost.trace.clear();
}

}  // namespace redlab
