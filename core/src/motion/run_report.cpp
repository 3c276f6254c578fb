#include "redlab/motion/run_report.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "redlab/motion/comparison.h"

namespace redlab {
namespace {

// At most 32 tasks have a bit of their own in the history (TrajectoryHistory::activeTaskBits).
constexpr std::size_t kTrackedTasks = 32;

}  // namespace

double jointDrift(const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& q1) {
  return (q - q1).norm();
}

bool isClosedPath(const TrajectoryPath& path, const Eigen::Vector2d& start) {
  return path.type == PathType::Polyline && !path.points.empty() &&
         (path.points.back() - start).norm() <= kClosedPathGap;
}

RunReporter::RunReporter(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                         const std::vector<Obstacle>& obstacles,
                         const CollisionCheckOptions& bodies)
    : problem_(problem),
      plan_(plan),
      obstacles_(obstacles),
      bodies_(problem.model, obstacles, bodies),
      insideSoi_(problem.model, obstacles, CollisionCheckOptions::linkLineVersusSoi()),
      activeSteps_(std::min(problem.tasks.size(), kTrackedTasks), 0) {
  if (recordsSaturation(problem))
    report_.saturation.emplace().saturatedSteps.assign(
        static_cast<std::size_t>(problem.model.dof()), 0);
  // Along a circle every cycle ends on a step (N is a multiple of K).
  if (plan.path.type == PathType::Circle) {
    report_.cycles = std::max(plan.path.cycles, 1);
    cycleSteps_ = plan.intervals / report_.cycles;
  }
}

void RunReporter::add(const TrajectoryHistory& history, int column, int index) {
  const auto q = history.q().col(column);
  if (index == 0) {
    q1_ = q;
    // A closed polyline is one cycle, known once x_1 is.
    if (isClosedPath(plan_.path, history.x().col(column).head<2>())) {
      report_.closedPath = true;
      report_.cycles = 1;
      cycleSteps_ = plan_.intervals;
    }
  }
  report_.recordedSteps = index + 1;
  if (report_.saturation)
    report_.saturation->add(history, column);
  report_.maxPathError = std::max(report_.maxPathError, history.pathDeviation(column));
  if (cycleSteps_ > 0 && index > 0 && index % cycleSteps_ == 0) {
    report_.cyclePostures.push_back(q);
    report_.cycleDrift.push_back(jointDrift(q, q1_));
  }
  if (!obstacles_.empty()) {
    const double time = history.time(column);
    bodies_.add(index, time, q);
    insideSoi_.add(index, time, q);
  }
  report_.limitViolationSteps += jointsOutsideLimits(problem_.model, q) > 0 ? 1 : 0;
  const std::uint32_t bits = history.activeTaskBits(column);
  for (std::size_t i = 0; i < activeSteps_.size(); ++i)
    activeSteps_[i] += (bits & (1u << i)) != 0 ? 1 : 0;
  report_.maxJointRate =
      std::max(report_.maxJointRate, history.jointRates().col(column).cwiseAbs().maxCoeff());
}

RunReport RunReporter::finish(const TrajectoryResult& result) {
  RunReport report = report_;
  report.recordedSteps = result.recordedSteps;
  report.reachedTarget = result.reachedTarget;
  report.failed = result.failed;
  report.cancelled = result.cancelled;
  report.message = result.message;
  report.endError = result.residual;
  report.contacts = bodies_.summary();
  report.soiSteps = insideSoi_.summary().collidingSteps;
  report.activeTaskSteps.clear();
  for (std::size_t i = 0; i < problem_.tasks.size(); ++i)
    report.activeTaskSteps.emplace_back(problem_.tasks[i]->name(),
                                        i < activeSteps_.size() ? activeSteps_[i] : 0);
  return report;
}

RunReport reportRun(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                    const std::vector<Obstacle>& obstacles, const TrajectoryResult& run,
                    const CollisionCheckOptions& bodies) {
  RunReporter reporter(problem, plan, obstacles, bodies);
  for (int k = 0; k < run.size(); ++k)
    reporter.add(run.history, k, k);
  return reporter.finish(run);
}

RunCollisionSummary checkTrajectory(const ArmModel& model, const TrajectoryResult& run,
                                    const std::vector<Obstacle>& obstacles,
                                    const CollisionCheckOptions& options) {
  RunCollisionMonitor monitor(model, obstacles, options);
  const TrajectoryHistory& history = run.history;
  for (int step = 0; step < run.size(); ++step)
    monitor.add(step, history.time(step), history.q().col(step));
  return monitor.summary();
}

int stepsInsideSurfaceOfInfluence(const ArmModel& model, const TrajectoryResult& run,
                                  const std::vector<Obstacle>& obstacles) {
  return checkTrajectory(model, run, obstacles, CollisionCheckOptions::linkLineVersusSoi())
      .collidingSteps;
}

}  // namespace redlab
