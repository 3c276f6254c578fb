// toJson() and parseScenario() round-trip every shipped file and every feature.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;

void expectSameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << what << " entry " << i;
}

void expectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.description, b.description);
  const ArmModel& x = a.problem.model;
  const ArmModel& y = b.problem.model;
  EXPECT_EQ(x.name, y.name);
  ASSERT_EQ(x.dof(), y.dof());
  for (int i = 0; i < x.dof(); ++i) {
    EXPECT_EQ(x.joints[i].type, y.joints[i].type);
    EXPECT_EQ(x.joints[i].length, y.joints[i].length);
    ASSERT_EQ(x.joints[i].limits.has_value(), y.joints[i].limits.has_value());
    if (x.joints[i].limits) {
      EXPECT_EQ(x.joints[i].limits->lower, y.joints[i].limits->lower);
      EXPECT_EQ(x.joints[i].limits->upper, y.joints[i].limits->upper);
      EXPECT_EQ(x.joints[i].limits->buffer, y.joints[i].limits->buffer);
    }
  }
  EXPECT_EQ(a.problem.space, b.problem.space);
  const ResolverSettings& s = a.problem.settings;
  const ResolverSettings& t = b.problem.settings;
  EXPECT_EQ(s.method, t.method);
  EXPECT_EQ(s.lambda, t.lambda);
  EXPECT_EQ(s.nullSpaceLambda, t.nullSpaceLambda);
  EXPECT_EQ(s.rankTolerance, t.rankTolerance);
  expectSameVector(s.mainWeights, t.mainWeights, "main weights");
  expectSameVector(s.dampingWeights, t.dampingWeights, "damping weights");
  expectSameVector(a.plan.initialPosture, b.plan.initialPosture, "initial posture");
  expectSameVector(a.plan.target, b.plan.target, "target");
  EXPECT_EQ(a.plan.period, b.plan.period);
  EXPECT_EQ(a.plan.intervals, b.plan.intervals);
  EXPECT_EQ(a.plan.deceleration, b.plan.deceleration);
  EXPECT_EQ(a.plan.integrator, b.plan.integrator);
  EXPECT_EQ(a.plan.reachTolerance, b.plan.reachTolerance);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].centre, b.obstacles[i].centre);
    EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
    EXPECT_EQ(a.obstacles[i].velocity, b.obstacles[i].velocity);
    EXPECT_EQ(a.obstacles[i].links, b.obstacles[i].links);
    EXPECT_EQ(a.obstacles[i].bodyRadius, b.obstacles[i].bodyRadius);
  }
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].type, b.tasks[i].type);
    EXPECT_EQ(a.tasks[i].rate, b.tasks[i].rate);
    EXPECT_EQ(a.tasks[i].weight, b.tasks[i].weight);
    expectSameVector(a.tasks[i].rates, b.tasks[i].rates, "task rates");
    expectSameVector(a.tasks[i].weights, b.tasks[i].weights, "task weights");
    EXPECT_EQ(a.tasks[i].w0, b.tasks[i].w0);
    EXPECT_EQ(a.tasks[i].criticalPoint, b.tasks[i].criticalPoint);
    EXPECT_EQ(a.tasks[i].recoveryGain, b.tasks[i].recoveryGain);
  }
  ASSERT_EQ(a.cost.has_value(), b.cost.has_value());
  if (a.cost) {
    EXPECT_EQ(a.cost->type, b.cost->type);
    EXPECT_EQ(a.cost->p, b.cost->p);
    expectSameVector(a.cost->centre, b.cost->centre, "cost centre");
    expectSameVector(a.cost->range, b.cost->range, "cost range");
    expectSameVector(a.cost->gain, b.cost->gain, "cost gain");
    EXPECT_EQ(a.cost->stepGain, b.cost->stepGain);
  }
  EXPECT_EQ(a.problem.tasks.size(), b.problem.tasks.size());
  EXPECT_EQ(a.problem.cost != nullptr, b.problem.cost != nullptr);
  EXPECT_EQ(a.problem.costGain, b.problem.costGain);
}

class ScenarioRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioRoundTrip, ShippedFileSurvivesToJsonAndBack) {
  const Scenario original = shipped(GetParam());
  const std::string text = toJson(original);
  const Scenario reread = parseScenario(text, "<round trip>");
  expectSameScenario(original, reread);
  EXPECT_EQ(toJson(reread), text);
  // The rebuilt problem runs to the same posture, bit for bit.
  TrajectoryPlan shortPlan = original.plan;
  shortPlan.intervals = 50;
  const TrajectoryResult a = runTrajectory(original.problem, shortPlan, original.obstacles);
  const TrajectoryResult b = runTrajectory(reread.problem, shortPlan, reread.obstacles);
  expectSameVector(a.finalPosture(), b.finalPosture(), "posture after 50 steps");
}

INSTANTIATE_TEST_SUITE_P(ScenarioShipped, ScenarioRoundTrip,
                         ::testing::ValuesIn(samples::kShippedScenarios), [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

TEST(ScenarioRoundTripOf, EveryFeatureAtOnce) {
  // Values chosen to be awkward for a writer: one-sided limits, a pose task space, 0.1 (not
  // exact in binary), tiny and huge numbers, rk4, and every task and the cost.
  const char* text = R"({
    "version": 1, "name": "everything", "title": "All fields", "description": "Line one.\nTwo \"quoted\".",
    "arm": {"name": "custom", "joints": [
      {"type": "P", "length": 0, "limits": {"lower": -1e-300, "upper": null, "buffer": 0.1}},
      {"type": "R", "length": 0.7, "limits": {"upper": 1.5707963267948966, "buffer": 0}},
      {"type": "R", "length": 0.3},
      {"type": "R", "length": 0.2, "limits": {"lower": -2, "upper": 2, "buffer": 0.25}}]},
    "task_space": "pose",
    "initial_posture": [0.1, 0.2, 0.3, 0.4],
    "target": [0.9, 0.3, 0.5],
    "trajectory": {"period": 12.5, "intervals": 10, "deceleration": 2.5, "integrator": "rk4",
                   "reach_tolerance": 1e-6},
    "method": {"name": "config", "lambda": 0.3, "null_space_lambda": 0.05, "rank_tolerance": 1e-9,
               "main_weights": [3, 3, 1], "damping_weights": [0.1, 0, 0.2, 1e+12]},
    "tasks": [{"type": "orientation", "rate": -0.5, "weight": 2},
              {"type": "joint_positions", "rates": [0, 0.1, 0, 0], "weights": [0, 1, 0, 0]},
              {"type": "joint_positions"},
              {"type": "joint_limits", "w0": 75},
              {"type": "obstacles", "weight": 500, "critical_point": "line",
               "recovery_gain": 1.5}],
    "cost": {"type": "quadratic", "centre": [0, 0, 0, 0], "range": [1, 2, 3, 4], "step_gain": 0.5},
    "obstacles": [{"centre": [0.5, 0.5], "radius": 0.1, "velocity": [0.01, -0.02], "links": [3, 1]},
                  {"centre": [-0.5, 0.2], "radius": 0.05}]
  })";
  const Scenario original = parseScenario(text, "everything.json");
  const std::string written = toJson(original);
  const Scenario reread = parseScenario(written, "written.json");
  expectSameScenario(original, reread);
  EXPECT_EQ(toJson(reread), written);
  EXPECT_EQ(reread.obstacles[0].links, (std::vector<int>{2, 0}));  // 0-based in code
  EXPECT_NE(written.find("\"links\": [3, 1]"), std::string::npos) << written;
  EXPECT_NE(written.find("\"upper\": null"), std::string::npos);
  // The quoted description, the orientation target and the integrator survive.
  EXPECT_EQ(reread.description, "Line one.\nTwo \"quoted\".");
  EXPECT_EQ(reread.plan.integrator, Integrator::RungeKutta4);
  EXPECT_EQ(reread.problem.space, TaskSpace::PositionOrientation);
}

TEST(ScenarioRoundTripOf, ObstacleBodyRadiusIsWrittenOnlyWhenGiven) {
  Scenario scenario = shipped("example-2.9");
  ASSERT_EQ(scenario.obstacles.size(), 1u);
  // Without the field the body is derived from r_o, and stays derived through a save.
  EXPECT_FALSE(scenario.obstacles[0].bodyRadius.has_value());
  EXPECT_DOUBLE_EQ(scenario.obstacles[0].effectiveBodyRadius(), 0.13);
  const std::string derived = toJson(scenario);
  EXPECT_EQ(derived.find("body_radius"), std::string::npos) << derived;
  EXPECT_FALSE(parseScenario(derived, "derived").obstacles[0].bodyRadius.has_value());

  scenario.obstacles[0].bodyRadius = 0.1;  // not exact in binary
  const std::string given = toJson(scenario);
  EXPECT_NE(given.find("\"body_radius\": 0.1"), std::string::npos) << given;
  const Scenario reread = parseScenario(given, "given");
  ASSERT_TRUE(reread.obstacles[0].bodyRadius.has_value());
  EXPECT_EQ(*reread.obstacles[0].bodyRadius, 0.1);
  EXPECT_EQ(reread.obstacles[0], scenario.obstacles[0]);
  EXPECT_EQ(toJson(reread), given);
  EXPECT_TRUE(reread.warnings.empty());
  // Equal to the radius is allowed: a body that fills its surface of influence.
  scenario.obstacles[0].bodyRadius = scenario.obstacles[0].radius;
  EXPECT_EQ(parseScenario(toJson(scenario), "full").obstacles[0].bodyRadius, 0.15);
}

TEST(ScenarioRoundTripOf, UnchangedPresetIsWrittenByName) {
  const std::string written = toJson(shipped("example-2.6"));
  EXPECT_NE(written.find("\"arm\": \"PRR\""), std::string::npos) << written;
  Scenario edited = shipped("example-2.6");
  edited.problem.model.joints[1].length = 0.6;
  const std::string custom = toJson(edited);
  EXPECT_EQ(custom.find("\"arm\": \"PRR\""), std::string::npos);
  EXPECT_EQ(parseScenario(custom, "edited").problem.model.joints[1].length, 0.6);
}

TEST(ScenarioRoundTripOf, RebuildAfterEditingTheTaskData) {
  Scenario scenario = shipped("example-2.7");
  scenario.tasks[0].w0 = 80.0;
  rebuildScenarioProblem(scenario);
  const Scenario reread = parseScenario(toJson(scenario), "edited");
  EXPECT_EQ(reread.tasks[0].w0, 80.0);
  expectSameScenario(scenario, reread);
}

// The method's members come from the catalogue: its own parameters always, another method's
// when they differ from their default (so switching methods and saving keeps them), in the
// reader's order.
TEST(ScenarioRoundTripOf, MethodFieldsAreTheMethodsOwnAndTheChangedOthers) {
  Scenario scenario = shipped("compare-sdls-dls");
  ASSERT_EQ(scenario.problem.settings.method, Method::SelectivelyDamped);
  scenario.problem.settings.gammaMax = 0.5;
  scenario.problem.settings.method = Method::PseudoInverse;
  const std::string pinv = toJson(scenario);
  EXPECT_NE(pinv.find(R"("method": {"name": "pinv", "gamma_max": 0.5})"), std::string::npos)
      << pinv;
  EXPECT_EQ(parseScenario(pinv, "pinv").problem.settings.gammaMax, 0.5);
  scenario.problem.settings.method = Method::DampedLeastSquares;
  scenario.problem.settings.rankTolerance = 1e-9;
  scenario.problem.settings.rateBounds = Eigen::VectorXd::Constant(3, 0.4);
  const std::string dls = toJson(scenario);
  // The members in the reader's order, within the scene's own "method" (before "compare").
  std::size_t at = dls.find("\"method\": {");
  for (const char* member :
       {"\"name\": \"dls\"", "\"lambda\": 0.1", "\"rank_tolerance\": 1e-09", "\"gamma_max\": 0.5",
        "\"qdot_max\": [0.4, 0.4, 0.4]", "\"compare\""}) {
    const std::size_t next = dls.find(member, at);
    ASSERT_NE(next, std::string::npos) << member << " after " << at << " in " << dls;
    at = next;
  }
  EXPECT_EQ(dls.find("null_space_lambda"), std::string::npos) << dls;
  const Scenario reread = parseScenario(dls, "dls");
  expectSameScenario(scenario, reread);
  EXPECT_EQ(reread.problem.settings.rateBounds, scenario.problem.settings.rateBounds);
}

}  // namespace
}  // namespace redlab
