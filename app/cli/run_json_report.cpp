#include "cli/run_json_report.h"

#include <string>
#include <vector>

#include "cli/json_numbers.h"
#include "cli/json_text.h"
#include "redlab/methods/velocity_resolver.h"

namespace redlab::cli {
namespace {

std::string outcomeMessage(const TrajectoryResult& result) {
  if (!result.message.empty())
    return result.message;
  return result.reachedTarget ? "reached the target" : "";
}

OrderedJson checkOptionsJson(const CollisionCheckOptions& options,
                             const std::vector<Obstacle>& obstacles) {
  OrderedJson json;
  json["engine"] = "box2d";
  json["link_shape"] = options.shape == LinkShape::Capsule ? "capsule" : "thin_box";
  json["link_thickness"] = jsonNumber(options.linkThickness);
  const bool bodies = options.obstacleDisc == ObstacleDisc::Body;
  json["obstacle_disc"] = bodies ? "body" : "surface_of_influence";
  // The radius of each disc checked, in obstacle order (the file's or the default body).
  OrderedJson radii = OrderedJson::array();
  for (const Obstacle& obstacle : obstacles)
    radii.push_back(jsonNumber(bodies ? obstacle.effectiveBodyRadius() : obstacle.radius));
  json["obstacle_radii"] = std::move(radii);
  return json;
}

void addCollisions(const RunOutcome& outcome, OrderedJson& report) {
  const RunCollisionSummary& c = outcome.report.contacts;
  report["collision_check"] = checkOptionsJson(outcome.checkOptions, outcome.scenario.obstacles);
  report["collisions"] = c.collidingSteps;
  report["soi_steps"] = outcome.report.soiSteps;
  OrderedJson touches = OrderedJson::array();
  for (const RunCollisionSummary::Touch& touch : c.touches)
    touches.push_back({{"step", bookStep(touch.step)},
                       {"time", jsonNumber(touch.time)},
                       {"link", touch.link + 1},
                       {"obstacle", touch.obstacle + 1}});
  report["touches"] = std::move(touches);
  // touches lists the first RunCollisionSummary::kTouchesKept episodes; this counts them all.
  report["touch_count"] = c.touchCount;
  const bool measured = c.minClearanceStep >= 0;
  report["min_clearance"] = measured ? jsonNumber(c.minClearance) : OrderedJson(nullptr);
  report["min_clearance_step"] =
      measured ? OrderedJson(bookStep(c.minClearanceStep)) : OrderedJson(nullptr);
  report["min_clearance_time"] = measured ? jsonNumber(c.minClearanceTime) : OrderedJson(nullptr);
}

// sns: how much the joint-rate box slowed the task and which joints it held.
void addSaturation(const SaturationTally& tally, OrderedJson& report) {
  report["min_task_scale"] = jsonNumber(tally.minTaskScale);
  report["scaled_steps"] = tally.scaledSteps;
  OrderedJson joints = OrderedJson::array();
  for (std::size_t i = 0; i < tally.saturatedSteps.size(); ++i)
    if (tally.saturatedSteps[i] > 0)
      joints.push_back({{"joint", i + 1}, {"steps", tally.saturatedSteps[i]}});
  report["saturated_joints"] = std::move(joints);
}

OrderedJson runReport(const RunOutcome& outcome) {
  const Scenario& s = outcome.scenario;
  const TrajectoryResult& result = outcome.result;
  const RunReport& figures = outcome.report;
  OrderedJson report;
  report["scenario"] = s.name;
  report["title"] = s.title;
  report["source"] = s.source;
  report["method"] = methodInfo(s.problem.settings.method).key;
  report["integrator"] = integratorKey(s.plan.integrator);
  report["intervals"] = s.plan.intervals;
  report["period"] = jsonNumber(s.plan.period);
  report["steps"] = result.recordedSteps;
  report["q_final"] = jsonVector(result.finalPosture());
  report["x_final"] = jsonVector(result.finalTaskPosition());
  const bool alongPath = s.plan.path.type != PathType::Line;
  // Along a path the run ends at the path's end point, which the report shows as the target.
  report["target"] =
      alongPath ? jsonVector(Eigen::VectorXd(result.goal)) : jsonVector(s.plan.target);
  report["residual"] = jsonNumber(result.residual);
  report["reach_tolerance"] = jsonNumber(s.plan.reachTolerance);
  report["reached"] = result.reachedTarget;
  report["failed"] = result.failed;
  report["message"] = outcomeMessage(result);
  if (alongPath) {
    report["path"] = pathTypeKey(s.plan.path.type);
    report["path_gain"] = jsonNumber(s.plan.pathGain);
    report["max_path_error"] = jsonNumber(figures.maxPathError);
  }
  // A circle, and a closed polyline as a circle of one cycle.
  if (figures.cycles > 0) {
    OrderedJson postures = OrderedJson::array();
    for (const Eigen::VectorXd& q : figures.cyclePostures)
      postures.push_back(jsonVector(q));
    report["cycle_postures"] = std::move(postures);
    OrderedJson drift = OrderedJson::array();
    for (double value : figures.cycleDrift)
      drift.push_back(jsonNumber(value));
    report["cycle_drift"] = std::move(drift);
  }
  if (figures.saturation)
    addSaturation(*figures.saturation, report);
  report["max_joint_rate"] = jsonNumber(figures.maxJointRate);
  report["limit_violation_steps"] = figures.limitViolationSteps;
  addCollisions(outcome, report);
  OrderedJson active = OrderedJson::object();
  for (const auto& [name, steps] : figures.activeTaskSteps)
    active[name] = steps;
  report["active_task_steps"] = std::move(active);
  report["warnings"] = s.warnings;
  return report;
}

}  // namespace

void writeRunJsonReport(const RunOutcome& outcome, std::ostream& out) {
  out << jsonText(runReport(outcome));
}

void writeRunJsonReports(const std::vector<RunOutcome>& outcomes, std::ostream& out) {
  if (outcomes.size() == 1) {
    writeRunJsonReport(outcomes.front(), out);
    return;
  }
  OrderedJson runs = OrderedJson::array();
  for (const RunOutcome& outcome : outcomes) {
    if (!outcome.refused.empty()) {
      runs.push_back({{"variant", outcome.variant}, {"refused", outcome.refused}});
      continue;
    }
    OrderedJson report;
    report["variant"] =
        outcome.variant.empty() ? OrderedJson(nullptr) : OrderedJson(outcome.variant);
    report.update(runReport(outcome));
    runs.push_back(std::move(report));
  }
  out << jsonText(runs);
}

}  // namespace redlab::cli
