// The "path" and "trajectory" sections of a scenario file, and the path checks the app runs
// on a drawn path (findScenarioPathIssue()).

#include <cmath>
#include <string>
#include <utility>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/path_gain_stability.h"
#include "redlab/motion/trajectory_path.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {
namespace {

// The shortest period: dt = T / N divides Eq. 2.69, so no quotient may overflow.
constexpr double kShortestPeriod = kMinPlanPeriod;

// Where a path's K_p dt is set: its path_gain when the file gives one, else its intervals or
// period, else the trajectory section (K_p, N and T all at their defaults).
Field gainField(const Field& root) {
  const auto trajectory = root.optionalMember("trajectory");
  if (!trajectory)
    return root.member("path");
  for (const char* key : {"path_gain", "intervals", "period", "integrator"})
    if (const auto member = trajectory->optionalMember(key))
      return *member;
  return *trajectory;
}

}  // namespace

TrajectoryPath readPath(const Field& field, const ArmModel& arm) {
  field.requireObject();
  TrajectoryPath path;
  path.type = readChoice(field.member("type"), scenario_detail::pathTypeNames(), "path type");
  switch (path.type) {
    case PathType::Line:
      field.allowOnly({"type"});
      break;
    case PathType::Polyline: {
      field.allowOnly({"type", "points"});
      const Field points = field.member("points");
      if (points.json().is_array() && points.json().empty())
        points.fail("a polyline needs at least one point after the start x_1 = f(q_1)");
      for (const Field& point : points.elements(1, kMaxPathPoints, "[x, y] in m")) {
        const Eigen::VectorXd p = point.vector(2, "x, y in m");
        checkReachable(point, arm, p);
        path.points.emplace_back(p[0], p[1]);
      }
      break;
    }
    case PathType::Circle: {
      field.allowOnly({"type", "centre", "cycles", "direction"});
      const Eigen::VectorXd centre = field.member("centre").vector(2, "x, y in m");
      path.centre = Eigen::Vector2d(centre[0], centre[1]);
      if (const auto cycles = field.optionalMember("cycles"))
        path.cycles = static_cast<int>(cycles->integer(1, kMaxPathCycles));
      if (const auto direction = field.optionalMember("direction"))
        path.direction =
            readChoice(*direction, scenario_detail::circleDirectionNames(), "direction");
      break;
    }
  }
  return path;
}

// The checks of a path that need the start x_1 = f(q_1), the plan's N and its integrator; sets
// the plan's target to the path's end point, which the reports show.
void checkPathStart(const Field& root, Scenario& scenario) {
  TrajectoryPlan& plan = scenario.plan;
  const ArmModel& arm = scenario.problem.model;
  const Field path = root.member("path");
  if (scenario.problem.space != TaskSpace::Position)
    path.fail("a polyline or circle needs \"task_space\": \"position\" (m = 2)");
  const std::string modelProblem = validateArmModel(arm);
  if (!modelProblem.empty())
    root.member("arm").fail(modelProblem);
  const Eigen::Vector2d start =
      forwardKinematics(arm, plan.initialPosture, TaskSpace::Position).head<2>();
  if (const auto issue = findPathIssue(plan.path, start, plan.intervals))
    throw ScenarioError(scenario.source, issue->field, issue->problem);
  const PathReference reference(plan.path, start, plan.period);
  if (plan.path.type == PathType::Circle) {
    // The circle's farthest and nearest points from the base must be within reach.
    const auto [nearest, farthest] =
        circleExtremes(plan.path.centre, (start - plan.path.centre).norm());
    const Field centre = path.member("centre");
    checkReachable(centre, arm, Eigen::VectorXd(farthest));
    checkReachable(centre, arm, Eigen::VectorXd(nearest));
  }
  plan.target = reference.end();
  // At or past the integrator's stability bound the path error grows at every step and the run
  // diverges (path_gain_stability.h): refused, at the member that set K_p dt.
  if (const std::string problem = pathGainProblem(plan); !problem.empty())
    gainField(root).fail(problem);
}

void readTrajectory(const Field& field, TrajectoryPlan& plan, WarningList& warnings) {
  field.allowOnly(
      {"period", "intervals", "deceleration", "integrator", "reach_tolerance", "path_gain"});
  const bool line = plan.path.type == PathType::Line;
  if (const auto period = field.optionalMember("period")) {
    plan.period = period->numberAbove(0.0);
    if (plan.period < kShortestPeriod)
      period->fail("must be at least " + formatNumber(kShortestPeriod) + " s, got " +
                   formatNumber(plan.period));
  }
  if (const auto intervals = field.optionalMember("intervals"))
    plan.intervals = static_cast<int>(intervals->integer(1, kMaxIntervals));
  plan.deceleration = optionalNumberAbove(field, "deceleration", 0.0, plan.deceleration);
  // Eq. 2.69 overshoots from the first step and diverges for alpha > N (checkPlan(), and
  // docs/methods.md, "The deceleration alpha").
  if (line && plan.deceleration > plan.intervals) {
    const Field where = field.optionalMember("deceleration") ? *field.optionalMember("deceleration")
                                                             : *field.optionalMember("intervals");
    where.fail("alpha = " + formatNumber(plan.deceleration) +
               " must be at most N = " + std::to_string(plan.intervals) +
               " (a larger alpha overshoots the target and the run diverges)");
  }
  if (line && plan.deceleration < 1.0)
    warnings.add(field.memberPath("deceleration"),
                 "alpha < 1 covers only part of the remaining distance at every step, so the "
                 "run ends short of the target (the book asks for alpha > 1)");
  if (const auto integrator = field.optionalMember("integrator"))
    plan.integrator = readChoice(*integrator, scenario_detail::integratorNames(), "integrator");
  plan.reachTolerance = optionalNumberAtLeast(field, "reach_tolerance", 0.0, plan.reachTolerance);
  if (const auto gain = field.optionalMember("path_gain")) {
    plan.pathGain = gain->numberAbove(0.0);
    if (plan.pathGain > kMaxPathGain)
      gain->fail("must be at most 1e6 (1/s), got " + formatNumber(plan.pathGain));
  }
}

}  // namespace redlab::scenario_detail

namespace redlab {

using scenario_detail::circleExtremes;
using scenario_detail::kMaxPathCycles;
using scenario_detail::kMaxPathPoints;
using scenario_detail::reachProblem;

std::optional<PathIssue> findScenarioPathIssue(const Scenario& scenario, const TrajectoryPath& path,
                                               const Eigen::VectorXd& posture) {
  if (path.type == PathType::Line)
    return std::nullopt;
  const ArmModel& arm = scenario.problem.model;
  if (scenario.problem.space != TaskSpace::Position)
    return PathIssue{"path",
                     "a polyline or circle needs the position task alone (m = 2): "
                     "switch the orientation task off"};
  if (path.points.size() > kMaxPathPoints)
    return PathIssue{"path.points", "at most " + std::to_string(kMaxPathPoints) + " points"};
  for (std::size_t i = 0; path.type == PathType::Polyline && i < path.points.size(); ++i) {
    const std::string problem = reachProblem(arm, path.points[i]);
    if (!problem.empty())
      return PathIssue{"path.points[" + std::to_string(i) + "]", problem};
  }
  if (path.type == PathType::Circle && (path.cycles < 1 || path.cycles > kMaxPathCycles))
    return PathIssue{"path.cycles",
                     "must be a whole number from 1 to " + std::to_string(kMaxPathCycles)};
  const Eigen::Vector2d start = forwardKinematics(arm, posture, TaskSpace::Position).head<2>();
  if (auto issue = findPathIssue(path, start, scenario.plan.intervals))
    return issue;
  if (path.type == PathType::Circle) {
    const auto [nearest, farthest] = circleExtremes(path.centre, (start - path.centre).norm());
    for (const Eigen::Vector2d& point : {farthest, nearest}) {
      const std::string problem = reachProblem(arm, point);
      if (!problem.empty())
        return PathIssue{"path.centre", "the circle leaves the reach: " + problem};
    }
  }
  // A line's plan never used K_p: drawing a path on it must not start an unstable run.
  TrajectoryPlan plan = scenario.plan;
  plan.path = path;
  if (std::string problem = pathGainProblem(plan); !problem.empty())
    return PathIssue{"trajectory.path_gain", std::move(problem)};
  return std::nullopt;
}

}  // namespace redlab
