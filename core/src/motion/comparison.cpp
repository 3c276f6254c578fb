#include "redlab/motion/comparison.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace redlab {

int jointsOutsideLimits(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  int outside = 0;
  for (int i = 0; i < model.dof() && i < q.size(); ++i)
    if (const auto& limits = model.joints[i].limits)
      outside += (q[i] < limits->lower || q[i] > limits->upper) ? 1 : 0;
  return outside;
}

ComparisonFigures figuresOf(const std::string& label, const RunReport& report) {
  ComparisonFigures figures;
  figures.label = label;
  figures.finalError = report.endError;
  figures.reachedTarget = report.reachedTarget;
  figures.failed = report.failed;
  figures.message = report.message;
  if (report.recordedSteps == 0)
    return figures;  // nothing was run, so nothing was measured
  figures.largestDeviation = report.maxPathError;
  figures.largestJointRate = report.maxJointRate;
  figures.limitViolations = report.limitViolationSteps;
  figures.smallestClearance = report.contacts.minClearance;
  figures.collidingSteps = report.contacts.collidingSteps;
  if (!report.cycleDrift.empty())
    figures.cycleDrift = report.cycleDrift.back();
  return figures;
}

ComparisonFigures figuresOf(const std::string& label, const ArmModel& model,
                            const TrajectoryResult& run, const std::vector<Obstacle>& obstacles,
                            const CollisionCheckOptions& options) {
  RedundancyProblem problem;
  problem.model = model;
  const TrajectoryPlan plan;
  return figuresOf(label, reportRun(problem, plan, obstacles, run, options));
}

std::vector<ComparisonFigures> compareVariants(const std::vector<ComparisonVariant>& variants,
                                               const TrajectoryPlan& plan,
                                               const std::vector<Obstacle>& obstacles,
                                               const CollisionCheckOptions& options,
                                               std::vector<TrajectoryResult>* runs,
                                               const TrajectoryRecording& recording,
                                               std::vector<RunReport>* reports) {
  std::vector<ComparisonFigures> rows;
  rows.reserve(variants.size());
  if (runs)
    runs->clear();
  if (reports)
    reports->clear();
  for (const ComparisonVariant& variant : variants) {
    const auto start = std::chrono::steady_clock::now();
    TrajectoryResult run;
    std::optional<RunReport> report;
    try {
      // The figures are summed as the run streams, beside whatever the caller records.
      RunReporter reporter(variant.problem, plan, obstacles, options);
      TrajectoryRecording reporting = recording;
      reporting.onStep = [&](const TrajectoryHistory& history, int column, int index) {
        reporter.add(history, column, index);
        return !recording.onStep || recording.onStep(history, column, index);
      };
      run = runTrajectory(variant.problem, plan, obstacles, reporting);
      report = reporter.finish(run);
    } catch (const std::invalid_argument& error) {
      // A variant that does not fit the plan (e.g. the augmented method without n - m task
      // rows) is a row of its own that says why; the other variants still run.
      run.failed = true;
      run.message = error.what();
    }
    const double millis =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!report) {
      report.emplace();
      report->failed = true;
      report->message = run.message;
    }
    const bool cancelled = run.cancelled;
    if (cancelled) {
      // Whoever cancelled wants none of the figures.
      ComparisonFigures row;
      row.label = variant.label;
      row.message = run.message;
      rows.push_back(std::move(row));
    } else {
      rows.push_back(figuresOf(variant.label, *report));
    }
    rows.back().solveMillis = millis;
    if (runs)
      runs->push_back(std::move(run));
    if (reports)
      reports->push_back(std::move(*report));
    if (cancelled)
      break;
  }
  return rows;
}

}  // namespace redlab
