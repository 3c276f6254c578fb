// An arm among many obstacles of which only a few are near it at any step: what the broad
// phase (environment/broad_phase.h) is for. The run and its Box2D check should cost what is
// near the arm, not what is in the room, so the same arm runs with and without the obstacles
// side by side.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "crowded_arms.h"
#include "redlab/environment/collision_check.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"

namespace redlab::bench {
namespace {

// The geometry (samples::armInRoom(), crowded_arms.h). An arm of n = 32 revolute links, 2 m long in
// all, starts curled by 1.2 rad into an arc in the first quadrant and moves its tip to (0.8, 1.4)
// in N = 1000 steps under configuration control with the avoidance task (weight 1000, every link
// guarded). Its workspace is the disc of radius 2 m about the base; the 64 obstacles (r_o = 0.1 m)
// sit on an 8 x 8 grid of pitch 0.5 m covering the square [-2, 2]^2 around it, shifted by (0.45,
// 0.09) m so that the start posture and the tip's straight path keep 0.11 m from every centre
// (outside every surface of influence). A band of 2 r_o either side of a 2 m arm covers about 0.9
// m^2 of the 16 m^2 square, so about 4 of the 64 centres lie within 2 r_o of some link at a step
// (3.1 measured); the counter near_obstacles measures that mean over the run's instants, and the
// benchmark refuses a geometry whose mean exceeds kNearObstaclesAllowed. The task is active in
// about 900 of the 1000 steps and no link touches a body, though the arm, bent around the
// obstacles, ends a little short of the target (reached = 0).
using samples::armInRoom;
using samples::CrowdedArm;
constexpr double kNearObstaclesAllowed = 8.0;

// Mean over the run's instants of the obstacles whose centre lies within 2 r_o of some link
// segment, measured apart from the code under test with the clamped critical point.
double meanNearObstacles(const CrowdedArm& room, const TrajectoryResult& run) {
  if (run.size() == 0)
    return 0.0;
  double total = 0.0;
  for (int k = 0; k < run.size(); ++k) {
    const Eigen::VectorXd q = run.history.q().col(k);
    for (const Obstacle& obstacle : room.obstacles) {
      for (int link = 0; link < room.problem.model.dof(); ++link) {
        if (criticalPoint(room.problem.model, q, link, obstacle).distance < 2.0 * obstacle.radius) {
          total += 1.0;
          break;
        }
      }
    }
  }
  return total / run.size();
}

void BM_ArmAmongObstaclesRunAndBox2DCheck(benchmark::State& state) {
  const CrowdedArm room = armInRoom(state.range(0) != 0);
  TrajectoryResult run;
  RunCollisionSummary collisions;
  for (auto _ : state) {
    run = runTrajectory(room.problem, room.plan, room.obstacles);
    collisions = checkTrajectory(room.problem.model, run, room.obstacles);
    benchmark::DoNotOptimize(run.history.q().data());
    benchmark::DoNotOptimize(collisions.minClearance);
    benchmark::ClobberMemory();
  }
  if (run.failed) {
    state.SkipWithError(run.message.c_str());
    return;
  }
  const double near = meanNearObstacles(room, run);
  if (near > kNearObstaclesAllowed) {
    state.SkipWithError("more obstacles near the arm than the benchmark's geometry allows");
    return;
  }
  int activeSteps = 0;
  for (int k = 0; k < run.size(); ++k)
    activeSteps += run.history.activeTaskBits(k) != 0u;
  state.counters["obstacles"] = static_cast<double>(room.obstacles.size());
  state.counters["near_obstacles"] = near;
  state.counters["active_steps"] = activeSteps;
  state.counters["colliding_steps"] = collisions.collidingSteps;
  state.counters["reached"] = run.reachedTarget;
  state.counters["s_per_step"] = benchmark::Counter(
      static_cast<double>(run.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
// The bare arm, then the same arm among the 64 obstacles.
BENCHMARK(BM_ArmAmongObstaclesRunAndBox2DCheck)
    ->ArgName("obstacles")
    ->Arg(0)
    ->Arg(samples::kRoomGrid* samples::kRoomGrid)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace redlab::bench
