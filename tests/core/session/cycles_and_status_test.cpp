// The app's side of circles and cycles and of the status line: an N that K does not divide
// is rounded up (and said), a circle that leaves the reach is shrunk (and said), a large N
// says which click it waits for, an undo leaves no stale arm in the status, and the stuck
// message names each link-obstacle pair once.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "redlab/kinematics/arm_reach.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/session/stuck_watch.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

bool saysPart(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CyclesInTheApp, ANewKRoundsNUpAndSaysSo) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("cyclic-repeatability")}).ok());
  TrajectoryPath circle = session.scenario().plan.path;
  ASSERT_EQ(circle.type, PathType::Circle);
  const int before = session.scenario().plan.intervals;
  circle.cycles = 3;
  ASSERT_NE(before % 3, 0) << "the scene's N must not already be a multiple of 3";
  ASSERT_TRUE(session.apply(edit::SetPath{circle}).ok());
  const int after = session.scenario().plan.intervals;
  EXPECT_EQ(after % 3, 0);
  EXPECT_GT(after, before);
  EXPECT_LT(after - 3, before);
  EXPECT_TRUE(saysPart(session.statusNote(), std::to_string(after))) << session.statusNote();
  EXPECT_TRUE(saysPart(session.statusNote(), "K = 3")) << session.statusNote();
  // The rounded plan runs: each cycle ends on a step.
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  EXPECT_EQ(session.cyclePostures().size(), 3u);
  // The next edit has nothing beyond itself to say.
  const TrajectoryPlan plan = session.scenario().plan;
  ASSERT_TRUE(
      session.apply(edit::SetPlan{plan.period, plan.intervals, plan.deceleration, plan.integrator})
          .ok());
  EXPECT_TRUE(session.statusNote().empty()) << session.statusNote();
}

TEST(CyclesInTheApp, AnNThatKDoesNotDivideIsRoundedUp) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("cyclic-repeatability")}).ok());
  const TrajectoryPlan plan = session.scenario().plan;
  const int cycles = plan.path.cycles;
  ASSERT_GT(cycles, 1);
  const int asked = plan.intervals + 1;
  ASSERT_TRUE(
      session.apply(edit::SetPlan{plan.period, asked, plan.deceleration, plan.integrator}).ok());
  EXPECT_EQ(session.scenario().plan.intervals, plan.intervals + cycles);
  EXPECT_TRUE(saysPart(session.statusNote(), std::to_string(asked))) << session.statusNote();
  // A saved scene reads back: its N is one the file accepts.
  EXPECT_NO_THROW(parseScenario(toJson(session.currentScenario()), "<saved>"));
}

TEST(CyclesInTheApp, ACircleThatLeavesTheReachIsShrunkToFitWhenAsked) {
  Scenario scene = parseScenario(R"({"version": 1, "name": "3R", "arm": {"joints": [
      {"type": "R", "length": 0.5}, {"type": "R", "length": 0.5},
      {"type": "R", "length": 0.5}]}, "initial_posture": [0.2, 0.6, 0.6],
      "method": {"name": "pinv"}, "target": [0, 1]})",
                                 "<3R>");
  const Eigen::Vector2d start =
      forwardKinematics(scene.problem.model, scene.plan.initialPosture, TaskSpace::Position)
          .head<2>();
  // A target a quarter turn round the base from x_1: within reach, but the circle around it
  // through x_1 has its far side well beyond the 1.5 m reach.
  scene.plan.target = Eigen::Vector2d(0.9 * Eigen::Vector2d(-start.y(), start.x()));
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{scene}).ok()) << session.status();
  TrajectoryPath circle;
  circle.type = PathType::Circle;
  circle.centre = session.sceneTarget().head<2>();
  const EditOutcome refused = session.apply(edit::SetPath{circle});
  EXPECT_EQ(refused.error.rfind("path.centre: ", 0), 0u) << refused.error;
  ASSERT_TRUE(session.apply(edit::SetPath{circle, true}).ok());
  const TrajectoryPath& placed = session.scenario().plan.path;
  const double radius = (start - placed.centre).norm();
  const ReachAnnulus reach = reachAnnulus(session.model());
  EXPECT_LE(placed.centre.norm() + radius, reach.outer + 1e-9);
  EXPECT_LT(radius, (start - circle.centre).norm());
  EXPECT_GT(radius, 0.05);
  EXPECT_TRUE(saysPart(session.statusNote(), "leaves the reach")) << session.statusNote();
  EXPECT_NO_THROW(parseScenario(toJson(session.currentScenario()), "<saved>"));
}

TEST(CyclesInTheApp, ACircleAroundATargetAtTheStartGoesRoundAPointTowardTheBase) {
  // The default scene's arm rests on its target: a circle around it would have no radius.
  LabSession session;
  const Eigen::Vector2d start = session.pathStart();
  ASSERT_LT((session.sceneTarget().head<2>() - start).norm(), 1e-9);
  TrajectoryPath circle;
  circle.type = PathType::Circle;
  circle.centre = session.sceneTarget().head<2>();
  EXPECT_FALSE(session.apply(edit::SetPath{circle}).ok());
  ASSERT_TRUE(session.apply(edit::SetPath{circle, true}).ok());
  const TrajectoryPath& placed = session.scenario().plan.path;
  const double radius = (placed.centre - start).norm();
  EXPECT_GT(radius, 0.01);
  // Toward the base: the centre is nearer the base than x_1.
  EXPECT_LT(placed.centre.norm(), start.norm());
  EXPECT_TRUE(saysPart(session.statusNote(), "toward the base")) << session.statusNote();
}

TEST(StatusLine, AboveTheAutoReplanLimitAPlanEditSaysWhatItWaitsFor) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.6")}).ok());
  ASSERT_TRUE(session.trajectory().has_value());
  const TrajectoryPlan plan = session.scenario().plan;
  const int large = 2 * kMaxAutoReplanIntervals;
  ASSERT_TRUE(
      session.apply(edit::SetPlan{plan.period, large, plan.deceleration, plan.integrator}).ok());
  EXPECT_TRUE(session.runSummary().empty());
  EXPECT_EQ(session.status(), LabSession::waitsForPlan(large));
  EXPECT_TRUE(saysPart(session.status(), "N = " + std::to_string(large) + ": press Plan (" +
                                             kPlanShortcut + ") to plan"))
      << session.status();
}

TEST(StatusLine, AfterAnUndoTheStatusDescribesTheArmAsItNowIs) {
  LabSession session;
  const SceneSnapshot before = session.snapshot();
  const int joints = session.model().dof();
  ArmModel longer = session.model();
  longer.joints.push_back(Joint{JointType::Revolute, 0.2, std::nullopt});
  ASSERT_TRUE(session.apply(edit::SetArm{longer}).ok());
  EXPECT_TRUE(saysPart(session.status(), std::to_string(joints + 1) + " joints"))
      << session.status();
  ASSERT_TRUE(session.restore(before).empty());
  EXPECT_EQ(session.model().dof(), joints);
  EXPECT_FALSE(saysPart(session.status(), std::to_string(joints + 1) + " joints"))
      << session.status();
  EXPECT_TRUE(saysPart(session.status(), std::to_string(joints) + " joints")) << session.status();
}

// How often `part` occurs in `text`.
int timesSaid(const std::string& text, const std::string& part) {
  int count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++count;
  return count;
}

TEST(StuckMessage, EachPairOnceAndLongListsSummarised) {
  // A 32-link arm whose last three links are held by 14 obstacles, each pair reported by
  // two tasks (as a repeated row would), and link 5 by O3 alone.
  std::vector<ObstacleHold> holds;
  for (int copy = 0; copy < 2; ++copy) {
    for (int link = 29; link < 32; ++link)
      for (int obstacle = 0; obstacle < 14; ++obstacle)
        holds.push_back({link, obstacle});
    holds.push_back({4, 2});
  }
  const std::string text = describeObstacleHolds(holds);
  EXPECT_EQ(timesSaid(text, "link 5 held by O3"), 1) << text;
  EXPECT_EQ(timesSaid(text, "links 30\u201332 held by 14 obstacles: O1, O2, O3, \u2026"), 1)
      << text;
  EXPECT_EQ(timesSaid(text, "O14"), 0) << text;
  EXPECT_LT(text.size(), 120u) << text;
  // Small lists are named in full, with each obstacle once per group.
  const std::string two = describeObstacleHolds({{0, 0}, {0, 1}, {1, 0}, {1, 1}, {3, 2}});
  EXPECT_EQ(two, "links 1\u20132 held by O1 and O2; link 4 held by O3");
  // Past three groups the rest is counted, not listed.
  std::vector<ObstacleHold> scattered;
  for (int link = 0; link < 32; link += 2)
    scattered.push_back({link, link % 5});
  const std::string many = describeObstacleHolds(scattered);
  EXPECT_EQ(timesSaid(many, " held by O"), 3) << many;
  EXPECT_TRUE(saysPart(many, "13 more links held")) << many;
  EXPECT_TRUE(describeObstacleHolds({}).empty());
}

}  // namespace
}  // namespace redlab
