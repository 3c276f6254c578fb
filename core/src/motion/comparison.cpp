#include "redlab/motion/comparison.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace redlab {

int jointsOutsideLimits(const ArmModel& model, const Eigen::VectorXd& q) {
  int outside = 0;
  for (int i = 0; i < model.dof() && i < q.size(); ++i)
    if (const auto& limits = model.joints[i].limits)
      outside += (q[i] < limits->lower || q[i] > limits->upper) ? 1 : 0;
  return outside;
}

ComparisonFigures figuresOf(const std::string& label, const ArmModel& model,
                            const TrajectoryResult& run, const std::vector<Obstacle>& obstacles,
                            const CollisionCheckOptions& options) {
  ComparisonFigures figures;
  figures.label = label;
  figures.finalError = run.residual;
  figures.reachedTarget = run.reachedTarget;
  figures.failed = run.failed;
  figures.message = run.message;
  const TrajectoryHistory& history = run.history;
  if (history.steps() == 0)
    return figures;
  figures.largestDeviation = history.pathDeviation().maxCoeff();
  figures.largestJointRate = history.jointRates().cwiseAbs().maxCoeff();
  for (int k = 0; k < history.steps(); ++k)
    figures.limitViolations += jointsOutsideLimits(model, history.q().col(k)) > 0 ? 1 : 0;
  const RunCollisionSummary collisions = checkTrajectory(model, run, obstacles, options);
  figures.smallestClearance = collisions.minClearance;
  figures.collidingSteps = collisions.collidingSteps;
  return figures;
}

std::vector<ComparisonFigures> compareVariants(const std::vector<ComparisonVariant>& variants,
                                               const TrajectoryPlan& plan,
                                               const std::vector<Obstacle>& obstacles,
                                               const CollisionCheckOptions& options,
                                               std::vector<TrajectoryResult>* runs,
                                               const TrajectoryRecording& recording) {
  std::vector<ComparisonFigures> rows;
  rows.reserve(variants.size());
  if (runs)
    runs->clear();
  for (const ComparisonVariant& variant : variants) {
    const auto start = std::chrono::steady_clock::now();
    TrajectoryResult run;
    try {
      run = runTrajectory(variant.problem, plan, obstacles, recording);
    } catch (const std::invalid_argument& error) {
      // A variant that does not fit the plan (e.g. the augmented method without n - m task
      // rows) is a row of its own that says why; the other variants still run.
      run.failed = true;
      run.message = error.what();
    }
    const double millis =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const bool cancelled = run.cancelled;
    if (cancelled) {
      // Not checked: whoever cancelled wants none of the figures, and the Box2D check of a
      // partial run of up to 10^7 steps would keep them waiting.
      ComparisonFigures row;
      row.label = variant.label;
      row.message = run.message;
      rows.push_back(std::move(row));
    } else {
      rows.push_back(figuresOf(variant.label, variant.problem.model, run, obstacles, options));
    }
    rows.back().solveMillis = millis;
    if (runs)
      runs->push_back(std::move(run));
    if (cancelled)
      break;
  }
  return rows;
}

}  // namespace redlab
