// Whole position-level runs (Sec. 2.3) as the speed targets name them: the 1000-step run of
// Example 2.6, Example 2.9 with the Box2D check of every recorded step, and a guarded arm
// built in code whose joint and obstacle counts are the benchmark's arguments.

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
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"

namespace redlab::bench {
namespace {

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

// samples::guardedArm() (crowded_arms.h): n links past `obstacleCount` obstacles that the
// links brush, switching the avoidance task on.
void BM_GuardedArmRunAndBox2DCheck(benchmark::State& state) {
  const samples::CrowdedArm arm =
      samples::guardedArm(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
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
