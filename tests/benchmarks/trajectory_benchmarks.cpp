// Whole position-level runs (Sec. 2.3) as the speed targets name them: the 1000-step run of
// Example 2.6, Example 2.9 with the Box2D check of every recorded step, and a guarded arm
// built in code whose joint and obstacle counts are the benchmark's arguments.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"

namespace redlab::bench {
namespace {

using samples::kProblemSpace;

// Loading and validating the file is not part of the timed run.
Scenario shippedScenario(const char* name) {
  return loadScenarioFile(findScenario(name));
}

// A run that stopped early did less work, so its timing would mislead.
bool skipUnlessCompleted(benchmark::State& state, const TrajectoryResult& run) {
  if (!run.failed)
    return true;
  state.SkipWithError(run.message.c_str());
  return false;
}

void keep(const TrajectoryResult& run) {
  benchmark::DoNotOptimize(run.history.q().data());
  benchmark::ClobberMemory();
}

// runTrajectory() alone on a shipped scenario.
void BM_ScenarioRun(benchmark::State& state, const char* name) {
  const Scenario scenario = shippedScenario(name);
  TrajectoryResult run;
  for (auto _ : state) {
    run = runTrajectory(scenario);
    keep(run);
  }
  if (skipUnlessCompleted(state, run))
    state.counters["steps"] = run.size();
}
BENCHMARK_CAPTURE(BM_ScenarioRun, Example26, "example-2.6")->Unit(benchmark::kMicrosecond);

void runAndCheck(benchmark::State& state, const RedundancyProblem& problem,
                 const TrajectoryPlan& plan, const std::vector<Obstacle>& obstacles) {
  TrajectoryResult run;
  RunCollisionSummary collisions;
  for (auto _ : state) {
    run = runTrajectory(problem, plan, obstacles);
    collisions = checkTrajectory(problem.model, run, obstacles);
    keep(run);
    benchmark::DoNotOptimize(collisions.minClearance);
  }
  if (!skipUnlessCompleted(state, run))
    return;
  // What the run did, so a change of geometry that switches the task off shows in the table.
  int activeSteps = 0;
  for (int k = 0; k < run.size(); ++k)
    activeSteps += run.history.activeTaskBits(k) != 0u;
  state.counters["active_steps"] = activeSteps;
  state.counters["colliding_steps"] = collisions.collidingSteps;
  state.counters["reached"] = run.reachedTarget;
}

void BM_Example29RunAndBox2DCheck(benchmark::State& state) {
  const Scenario scenario = shippedScenario("example-2.9");
  runAndCheck(state, scenario.problem, scenario.plan, scenario.obstacles);
}
BENCHMARK(BM_Example29RunAndBox2DCheck)->Unit(benchmark::kMicrosecond);

// The two halves of the benchmark above, to see where the time goes.
BENCHMARK_CAPTURE(BM_ScenarioRun, Example29, "example-2.9")->Unit(benchmark::kMicrosecond);

void BM_Example29Box2DCheckOnly(benchmark::State& state) {
  const Scenario scenario = shippedScenario("example-2.9");
  const TrajectoryResult run = runTrajectory(scenario);
  for (auto _ : state) {
    const RunCollisionSummary collisions =
        checkTrajectory(scenario.problem.model, run, scenario.obstacles);
    benchmark::DoNotOptimize(collisions.minClearance);
  }
  skipUnlessCompleted(state, run);
}
BENCHMARK(BM_Example29Box2DCheckOnly)->Unit(benchmark::kMicrosecond);

// An arm of n revolute links, 2 m long in all, curled by 1.2 rad into an arc in the first
// quadrant, moving its tip up and to the left to (0.8, 1.4) past `obstacleCount` obstacles
// that guard every link. They have radius 0.1 m and sit 0.08 m outside the straight path of
// the tip, spread from 10 % to 90 % of it, so the links brush their surfaces of influence and
// switch the avoidance task on, yet every variant still reaches the target.
struct GuardedArm {
  RedundancyProblem problem;
  TrajectoryPlan plan;
  std::vector<Obstacle> obstacles;
};

GuardedArm guardedArm(int links, int obstacleCount) {
  GuardedArm arm;
  RedundancyProblem& problem = arm.problem;
  problem.model.name = std::to_string(links) + "R";
  for (int i = 0; i < links; ++i)
    problem.model.joints.push_back({JointType::Revolute, 2.0 / links, {}});
  problem.settings.method = Method::ConfigurationControl;
  problem.settings.mainWeights = Eigen::VectorXd::Ones(2);
  problem.settings.dampingWeights = Eigen::VectorXd::Constant(links, 0.1);

  TrajectoryPlan& plan = arm.plan;
  plan.initialPosture = Eigen::VectorXd::Constant(links, 1.2 / std::max(links - 1, 1));
  plan.initialPosture[0] = 0.0;
  plan.target = Eigen::Vector2d(0.8, 1.4);
  plan.deceleration = 3.0;

  const Eigen::Vector2d start =
      forwardKinematics(problem.model, plan.initialPosture, kProblemSpace);
  const Eigen::Vector2d path = plan.target - start;
  Eigen::Vector2d outward(path.y(), -path.x());
  outward.normalize();
  if (outward.dot(start) < 0.0)
    outward = -outward;
  for (int j = 0; j < obstacleCount; ++j) {
    const double share = obstacleCount > 1 ? static_cast<double>(j) / (obstacleCount - 1) : 0.5;
    Obstacle obstacle;
    obstacle.centre = start + (0.1 + 0.8 * share) * path + 0.08 * outward;
    obstacle.radius = 0.1;
    arm.obstacles.push_back(obstacle);
  }
  if (obstacleCount > 0)
    problem.tasks.push_back(std::make_shared<ObstacleAvoidanceTask>(1000.0));
  return arm;
}

void BM_GuardedArmRunAndBox2DCheck(benchmark::State& state) {
  const GuardedArm arm =
      guardedArm(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  runAndCheck(state, arm.problem, arm.plan, arm.obstacles);
}
// Growth with n at 10 obstacles, then with the obstacle count at n = 20.
BENCHMARK(BM_GuardedArmRunAndBox2DCheck)
    ->ArgNames({"n", "obstacles"})
    ->Args({3, 10})
    ->Args({7, 10})
    ->Args({20, 10})
    ->Args({50, 10})
    ->Args({20, 0})
    ->Args({20, 1})
    ->Args({20, 5})
    ->Args({20, 20})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace redlab::bench
