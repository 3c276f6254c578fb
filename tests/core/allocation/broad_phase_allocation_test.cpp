// The broad phase reserves once: a run's step among many obstacles, with the posture and the
// obstacles moving from step to step so that the active pairs change, and the run's Box2D
// check allocate nothing once warm.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "allocation_counter.h"
#include "crowded_arms.h"
#include "redlab/environment/collision_check.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/motion/trajectory.h"

namespace redlab {
namespace {

using allocation::AllocationCount;
using allocation::countAllocations;

// Every tenth posture of the room's run, the obstacles nudged at each, twice: the first pass
// sizes the workspaces, the second must reuse them. The task is evaluated and stacked as a run
// does; DLS then solves, because configuration control sizes its stacked system by the active
// rows, which change from step to step here, and that is the solver's storage, not the broad
// phase's.
TEST(BroadPhaseAllocation, AStepAmongTheRoomsObstaclesAllocatesNothingOnceWarm) {
  const samples::CrowdedArm room = samples::armInRoom(true);
  const TrajectoryResult run = runTrajectory(room.problem, room.plan, room.obstacles);
  ASSERT_FALSE(run.failed) << run.message;
  std::vector<Obstacle> obstacles;
  ResolverSettings settings = room.problem.settings;
  settings.method = Method::DampedLeastSquares;
  VelocityResolver resolver(settings);
  RateStep step;
  const Eigen::VectorXd taskRate = Eigen::Vector2d(0.1, 0.05);
  Eigen::VectorXd q(room.problem.model.dof());
  int activeRows = 0;
  const auto pass = [&] {
    obstacles = room.obstacles;  // the same sizes, so no allocation
    for (int k = 0; k < run.size(); k += 10) {
      q = run.history.q().col(k);
      for (Obstacle& obstacle : obstacles)
        obstacle.centre.x() += k % 20 == 0 ? 0.003 : -0.003;  // moves, and comes back
      resolveRates(room.problem, obstacles, resolver, q, taskRate, step);
      activeRows += step.extra.activeRows();
    }
  };
  pass();
  const AllocationCount count = countAllocations(pass);
  EXPECT_EQ(count.operatorNew, 0);
  EXPECT_EQ(count.malloc, 0);
  EXPECT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_GT(activeRows, 0);  // the task was on in some of the steps
}

TEST(BroadPhaseAllocation, TheRunsBox2DCheckAllocatesNothingAfterItsFirstInstant) {
  const samples::CrowdedArm room = samples::armInRoom(true);
  const TrajectoryResult run = runTrajectory(room.problem, room.plan, room.obstacles);
  ASSERT_FALSE(run.failed) << run.message;
  RunCollisionMonitor monitor(room.problem.model, room.obstacles);
  monitor.add(0, run.history.time(0), run.history.q().col(0));
  const AllocationCount count = countAllocations([&] {
    for (int k = 1; k < run.size(); ++k)
      monitor.add(k, run.history.time(k), run.history.q().col(k));
  });
  EXPECT_EQ(count.operatorNew, 0);
  EXPECT_EQ(count.malloc, 0);
  EXPECT_TRUE(std::isfinite(monitor.summary().minClearance));
}

}  // namespace
}  // namespace redlab
