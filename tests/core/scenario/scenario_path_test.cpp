// The scenario file's "path", "trajectory.path_gain" and the joint_positions task's "joints"
// read, written back unchanged, and refused with the field's name.
#include <gtest/gtest.h>

#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

// A 3R arm whose tip starts at x_1 = (1.9, 0.4) or so; `extra` goes in before "method".
std::string scene(const std::string& extra, const std::string& method = R"({"name": "pinv"})") {
  return R"({"version": 1, "name": "paths", "arm": {"joints": [{"type": "R", "length": 1},
    {"type": "R", "length": 0.8}, {"type": "R", "length": 0.6}]},
    "initial_posture": [0.3, 1.2, 1.2], )" +
         extra + R"(, "method": )" + method + "}";
}

const std::string kCircle = R"("path": {"type": "circle", "centre": [0.57, 1.12], "cycles": 4})";

std::string rejectedField(const std::string& text) {
  try {
    parseScenario(text, "<test>");
  } catch (const ScenarioError& error) {
    EXPECT_LT(std::string(error.what()).size(), 300u) << error.what();
    return error.field();
  }
  return "(accepted)";
}

TEST(ScenarioPath, ACircleNeedsNoTargetAndEndsWhereItStarts) {
  const Scenario s = parseScenario(scene(kCircle), "<test>");
  EXPECT_TRUE(s.warnings.empty());
  const TrajectoryPath& path = s.plan.path;
  EXPECT_EQ(path.type, PathType::Circle);
  EXPECT_EQ(path.centre, Eigen::Vector2d(0.57, 1.12));
  EXPECT_EQ(path.cycles, 4);
  EXPECT_EQ(path.direction, CircleDirection::CounterClockwise);
  EXPECT_EQ(s.plan.pathGain, 10.0);
  // The target is the path's end point, which for a circle is x_1.
  const Eigen::Vector2d start =
      forwardKinematics(s.problem.model, s.plan.initialPosture, TaskSpace::Position).head<2>();
  EXPECT_LT((Eigen::Vector2d(s.plan.target) - start).norm(), 1e-13);
}

TEST(ScenarioPath, AGivenTargetIsIgnoredWithAWarning) {
  const Scenario s = parseScenario(
      scene(R"("target": [9, 9], "path": {"type": "polyline", "points": [[1, 1], [0.5, 1.5]]})"),
      "<test>");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].rfind("target: ", 0), 0u) << s.warnings[0];
  EXPECT_EQ(Eigen::Vector2d(s.plan.target), Eigen::Vector2d(0.5, 1.5));
}

TEST(ScenarioPath, AnExplicitLineIsTheDefaultAndStillNeedsItsTarget) {
  const Scenario line =
      parseScenario(scene(R"("target": [1, 1], "path": {"type": "line"})"), "<test>");
  EXPECT_EQ(line.plan.path.type, PathType::Line);
  EXPECT_EQ(toJson(line), toJson(parseScenario(scene(R"("target": [1, 1])"), "<test>")));
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "line"})")), "target");
}

TEST(ScenarioPath, PathsAndHeldJointsRoundTrip) {
  const char* extras[] = {
      R"("path": {"type": "circle", "centre": [0.57, 1.12], "cycles": 3, "direction": "cw"},
         "trajectory": {"intervals": 300, "path_gain": 0.1, "integrator": "rk4"})",
      R"("path": {"type": "polyline", "points": [[1, 1], [0.3, 0.1], [0.3, 0.1]]})",
      R"("target": [1, 1], "trajectory": {"path_gain": 25})",
  };
  for (const char* extra : extras) {
    SCOPED_TRACE(extra);
    const Scenario original =
        parseScenario(scene(extra, R"({"name": "augmented"}, "tasks": [{"type": "joint_positions",
              "joints": [2], "rates": [0.1], "weights": [2]}])"),
                      "<test>");
    const std::string written = toJson(original);
    const Scenario reread = parseScenario(written, "<written>");
    EXPECT_EQ(toJson(reread), written);
    EXPECT_EQ(reread.plan.path.type, original.plan.path.type);
    EXPECT_EQ(reread.plan.path.points, original.plan.path.points);
    EXPECT_EQ(reread.plan.path.centre, original.plan.path.centre);
    EXPECT_EQ(reread.plan.path.cycles, original.plan.path.cycles);
    EXPECT_EQ(reread.plan.path.direction, original.plan.path.direction);
    EXPECT_EQ(reread.plan.pathGain, original.plan.pathGain);
    EXPECT_EQ(Eigen::VectorXd(reread.plan.target), Eigen::VectorXd(original.plan.target));
    ASSERT_EQ(reread.tasks.size(), 1u);
    EXPECT_EQ(reread.tasks[0].joints, std::vector<int>{1});
    EXPECT_TRUE(reread.warnings.empty());
  }
}

TEST(ScenarioPath, BadPathsNameTheirField) {
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "polyline", "points": []})")), "path.points");
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "polyline"})")), "path.points");
  // The only point is the start itself: a path of no length.
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "polyline", "points": [[0.4694829652495317,
             1.349944124084881]]})")),
            "path.points");
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "polyline", "points": [[5, 0]]})")),
            "path.points[0]");
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "spiral"})")), "path.type");
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "circle", "centre": [0.4694829652495317,
             1.349944124084881]})")),
            "path.centre");
  // Around (2, 2) through x_1 the circle's far side is 4.5 m from the base: beyond the reach.
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "circle", "centre": [2, 2]})")), "path.centre");
  for (const char* cycles : {"0", "-2", "1.5", "\"two\""})
    EXPECT_EQ(rejectedField(scene(std::string(R"("path": {"type": "circle", "centre": [0.57, 1.12],
               "cycles": )") + cycles +
                                  "}")),
              "path.cycles")
        << cycles;
  EXPECT_EQ(rejectedField(scene(R"("path": {"type": "circle", "centre": [0.57, 1.12],
             "direction": "up"})")),
            "path.direction");
  EXPECT_EQ(rejectedField(scene(kCircle + R"(, "trajectory": {"intervals": 1001})")),
            "trajectory.intervals");
  for (const char* gain : {"0", "-1", "1000001"})
    EXPECT_EQ(rejectedField(scene(kCircle + R"(, "trajectory": {"path_gain": )" + gain + "}")),
              "trajectory.path_gain")
        << gain;
  EXPECT_EQ(rejectedField(scene(R"("task_space": "pose", )" + kCircle)), "path");
}

TEST(ScenarioPath, AlphaIsNotCheckedAlongAPath) {
  // alpha > N refuses a line, but a path does not use alpha.
  const Scenario s = parseScenario(
      scene(kCircle + R"(, "trajectory": {"intervals": 4, "deceleration": 9, "path_gain": 0.1})"),
      "<test>");
  EXPECT_TRUE(s.warnings.empty());
  // With K_p = 10 the same four steps of 2.5 s would overshoot more every step (K_p dt = 25,
  // past Euler's bound of 2): refused at the member that set dt, K_p being the default.
  EXPECT_EQ(rejectedField(scene(kCircle + R"(, "trajectory": {"intervals": 4})")),
            "trajectory.intervals");
  EXPECT_EQ(rejectedField(scene(R"("target": [1, 1], "trajectory": {"intervals": 4,
             "deceleration": 9})")),
            "trajectory.deceleration");
}

TEST(ScenarioHeldJoints, JointsAreOneBasedDistinctAndInRange) {
  const auto task = [](const std::string& joints, const std::string& rest = "") {
    return scene(R"("target": [1, 1])",
                 R"({"name": "augmented"}, "tasks": [{"type": "joint_positions", "joints": )" +
                     joints + rest + "}]");
  };
  const Scenario held = parseScenario(task("[3]"), "<test>");
  EXPECT_EQ(held.tasks[0].joints, std::vector<int>{2});
  EXPECT_EQ(held.problem.tasks[0]->rowCount(held.problem.model, Environment{}), 1);
  EXPECT_EQ(rejectedField(task("[0]")), "tasks[0].joints[0]");
  EXPECT_EQ(rejectedField(task("[4]")), "tasks[0].joints[0]");
  EXPECT_EQ(rejectedField(task("[1.5]")), "tasks[0].joints[0]");
  EXPECT_EQ(rejectedField(task("[]")), "tasks[0].joints");
  // Two rows for the augmented method, which needs n - m = 1, and a joint twice.
  EXPECT_EQ(rejectedField(task("[1, 2]")), "tasks");
  EXPECT_EQ(rejectedField(task("[2, 2]")), "tasks[0].joints[1]");
  // Rates and weights follow the rows: one per listed joint.
  EXPECT_EQ(rejectedField(task("[2]", R"(, "rates": [0, 0, 0])")), "tasks[0].rates");
  EXPECT_EQ(rejectedField(task("[2]", R"(, "weights": [1, 1, 1])")), "tasks[0].weights");
}

}  // namespace
}  // namespace redlab
