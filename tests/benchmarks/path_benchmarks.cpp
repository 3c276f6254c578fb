// The speed targets of the paths: a circle run of a 7R arm with N = 10^4 (under 10 ms), kept
// whole as the app plans it and streamed as the CLI runs it, and the workspace and
// singularity rasters of a 7R arm (under 200 ms) and of the 3R arm of the tests.

#include <benchmark/benchmark.h>

#include <vector>

#include "redlab/kinematics/kinematics.h"
#include "redlab/kinematics/workspace_map.h"
#include "redlab/motion/trajectory.h"

namespace redlab::bench {
namespace {

// A snake of seven equal revolute links, each limited to +-2 rad, 1.75 m long in all.
ArmModel sevenLinkSnake() {
  ArmModel arm;
  arm.name = "7R snake";
  for (int i = 0; i < 7; ++i) {
    Joint joint;
    joint.type = JointType::Revolute;
    joint.length = 0.25;
    JointLimits limits;
    limits.lower = -2.0;
    limits.upper = 2.0;
    joint.limits = limits;
    arm.joints.push_back(joint);
  }
  return arm;
}

// Five turns of a circle of radius 0.2 m beside the snake's tip, N = 10^4, pinv and Euler.
void circlePlan(RedundancyProblem& problem, TrajectoryPlan& plan) {
  problem.model = sevenLinkSnake();
  problem.space = TaskSpace::Position;
  problem.settings.method = Method::PseudoInverse;
  plan.initialPosture = Eigen::VectorXd::Constant(7, 0.3);
  const Eigen::Vector2d tip =
      forwardKinematics(problem.model, plan.initialPosture, TaskSpace::Position).head<2>();
  plan.target = tip;
  plan.period = 10.0;
  plan.intervals = 10'000;
  plan.path.type = PathType::Circle;
  plan.path.centre = tip - Eigen::Vector2d(0.2, 0.0);
  plan.path.cycles = 5;
}

void BM_CircleRun7R(benchmark::State& state) {
  RedundancyProblem problem;
  TrajectoryPlan plan;
  circlePlan(problem, plan);
  TrajectoryRecording recording;
  recording.keepEveryStep = state.range(0) != 0;
  TrajectoryResult run;
  for (auto _ : state) {
    run = runTrajectory(problem, plan, Environment{}, recording);
    benchmark::DoNotOptimize(run.history.q().data());
    benchmark::ClobberMemory();
  }
  if (run.failed || run.recordedSteps != plan.intervals + 1) {
    state.SkipWithError(run.message.c_str());
    return;
  }
  state.counters["steps"] = run.recordedSteps;
  if (recording.keepEveryStep)
    state.counters["max_path_error_m"] = run.history.pathDeviation().maxCoeff();
}
BENCHMARK(BM_CircleRun7R)->ArgName("kept")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The same arm, N and method along the book's straight line to the circle's far side: what
// the path itself costs on top of step 4.
void BM_LineRun7R(benchmark::State& state) {
  RedundancyProblem problem;
  TrajectoryPlan plan;
  circlePlan(problem, plan);
  plan.target = plan.path.centre - Eigen::Vector2d(0.2, 0.0);
  plan.path = TrajectoryPath{};
  TrajectoryResult run;
  for (auto _ : state) {
    run = runTrajectory(problem, plan, Environment{});
    benchmark::DoNotOptimize(run.history.q().data());
  }
  if (run.failed)
    state.SkipWithError(run.message.c_str());
}
BENCHMARK(BM_LineRun7R)->Unit(benchmark::kMillisecond);

void BM_WorkspaceMap(benchmark::State& state, int joints) {
  ArmModel arm = sevenLinkSnake();
  arm.joints.resize(static_cast<std::size_t>(joints));
  WorkspaceMapOptions options;
  options.cells = static_cast<int>(state.range(0));
  WorkspaceMap map;
  for (auto _ : state) {
    map = computeWorkspaceMap(arm, options);
    benchmark::DoNotOptimize(map.reachable.data());
  }
  state.counters["area_m2"] = map.reachableArea();
}
BENCHMARK_CAPTURE(BM_WorkspaceMap, 7R, 7)
    ->ArgName("cells")
    ->Arg(256)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WorkspaceMap, 3R, 3)
    ->ArgName("cells")
    ->Arg(256)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace redlab::bench
