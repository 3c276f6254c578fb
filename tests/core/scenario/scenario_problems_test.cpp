// The shipped files of the chapter's problems reach their targets as the book describes.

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
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "scenario_test_documents.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;
using scenario_test::expectPrintedEntries;

// Problem 2.6 prints tau_3 = -0.02 m; the file keeps the book's number and the reader warns.
// The book prints tau3 = -0.02 m; the files store the width 0.02 m (erratum T11) and load
// without a warning.
void expectSlideBufferOfTheBook(const Scenario& scenario) {
  EXPECT_TRUE(scenario.warnings.empty()) << scenario.warnings.front();
  ASSERT_TRUE(scenario.problem.model.joints[2].limits);
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[2].limits->buffer, 0.02);
}

struct Excursion {
  double lowest{1e300};
  double highest{-1e300};
};

Excursion jointExcursion(const TrajectoryResult& result, int joint) {
  return {result.history.q().row(joint).minCoeff(), result.history.q().row(joint).maxCoeff()};
}

// Smallest distance from the obstacle centre to any guarded link over the run: the link
// segment's clamped critical point, i.e. the true distance to the link line segment.
double closestGuardedLink(const Scenario& scenario, const TrajectoryResult& result,
                          const Obstacle& obstacle) {
  double closest = 1e300;
  for (int k = 0; k < result.size(); ++k)
    for (int link = 0; link < scenario.problem.model.dof(); ++link)
      if (obstacle.guards(link))
        closest = std::min(closest, criticalPoint(scenario.problem.model, result.history.q().col(k),
                                                  link, obstacle, CriticalPointRule::ClampToLink)
                                        .distance);
  return closest;
}

int stepsWithActiveTasks(const TrajectoryResult& result) {
  int steps = 0;
  for (int k = 0; k < result.size(); ++k)
    steps += result.history.activeTaskBits(k) != 0 ? 1 : 0;
  return steps;
}

TEST(ScenarioProblems, Problem2_6aInequalityConstraintsKeepTheSlideInItsRange) {
  const Scenario scenario = shipped("problem-2.6a");
  expectSlideBufferOfTheBook(scenario);
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrintedEntries(result.last().x, {1.78, 1.42});
  // The part-time task is soft: the slide enters the buffer [0.28, 0.3] but not past q3max.
  const Excursion q3 = jointExcursion(result, 2);
  EXPECT_GE(q3.lowest, -0.3);
  EXPECT_LE(q3.highest, 0.3);
  EXPECT_GT(q3.highest, 0.28);  // it did work inside the buffer
}

TEST(ScenarioProblems, Problem2_6bKinematicOptimizationKeepsTheSlideInItsRange) {
  const Scenario scenario = shipped("problem-2.6b");
  expectSlideBufferOfTheBook(scenario);
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrintedEntries(result.last().x, {1.78, 1.42});
  const Excursion q3 = jointExcursion(result, 2);
  EXPECT_GE(q3.lowest, -0.3);
  EXPECT_LE(q3.highest, 0.3);
}

TEST(ScenarioProblems, Problem2_7GuardedLinksKeepClearOfTheObstacle) {
  const Scenario scenario = shipped("problem-2.7");
  EXPECT_TRUE(scenario.warnings.empty());
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrintedEntries(result.last().x, {2.0, 0.0});
  ASSERT_EQ(scenario.obstacles.size(), 1u);
  const Obstacle& obstacle = scenario.obstacles[0];
  // Stretched along x at the target, links 2 and 3 would pass through the centre; the arm
  // bends and keeps every link outside the SOI, close to its edge (0.156 m vs r = 0.15 m),
  // so with the problem's numbers the task never has to switch on (see the description).
  const double closest = closestGuardedLink(scenario, result, obstacle);
  EXPECT_GT(closest, 0.0);
  EXPECT_GT(closest, obstacle.radius);
  EXPECT_LT(closest, obstacle.radius + 0.01);
  EXPECT_EQ(stepsWithActiveTasks(result), 0);
  // What `redundancy-cli run problem-2.7` reports, as the description says: no link inside
  // the surface of influence, and none touching the obstacle's body (r_o - 0.02 m).
  EXPECT_EQ(stepsInsideSurfaceOfInfluence(scenario.problem.model, result, scenario.obstacles), 0);
  const RunCollisionSummary contacts =
      checkTrajectory(scenario.problem.model, result, scenario.obstacles);
  EXPECT_FALSE(contacts.collided()) << contacts.collidingSteps << " steps";
  EXPECT_GT(contacts.minClearance, 0.01);
}

TEST(ScenarioProblems, Problem2_7WithALargerObstacleTheTaskActs) {
  // What the description suggests trying: r = 0.25 m switches the task on.
  Scenario scenario = shipped("problem-2.7");
  scenario.obstacles[0].radius = 0.25;
  rebuildScenarioProblem(scenario);
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  EXPECT_GT(stepsWithActiveTasks(result), 100);
  // Configuration control is a trade-off, so the link may dip slightly into the SOI.
  EXPECT_GT(closestGuardedLink(scenario, result, scenario.obstacles[0]), 0.24);
}

}  // namespace
}  // namespace redlab
