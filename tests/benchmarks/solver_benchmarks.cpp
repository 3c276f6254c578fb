// One velocity solve per method on a prepared J_e, with the solver and result reused as a
// controller reuses them, so the figures are the per-cycle cost without allocation.

#include <random>

#include <benchmark/benchmark.h>

#include "benchmark_helpers.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "redlab/methods/solvers/selectively_damped.h"
#include "redlab/methods/solvers/singularity_robust_priority.h"
#include "redlab/methods/solvers/task_priority.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "redlab/methods/tasks/additional_task.h"
#include "sample_arms.h"

namespace redlab::bench {
namespace {

using samples::kProblemRows;
using samples::lastJointsTask;
using samples::SampleProblem;
using samples::sampleProblem;

int jointCount(const benchmark::State& state) {
  return static_cast<int>(state.range(0));
}

void BM_PseudoInverse(benchmark::State& state) {
  const SampleProblem problem = sampleProblem(jointCount(state));
  PseudoInverseSolver solver;
  PseudoInverseResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_RowRank(benchmark::State& state) {
  const SampleProblem problem = sampleProblem(jointCount(state));
  RowRankPseudoInverseSolver solver;
  RowRankResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_NullSpace(benchmark::State& state) {
  const int n = jointCount(state);
  const SampleProblem problem = sampleProblem(n);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  const Eigen::VectorXd secondary = Eigen::VectorXd::NullaryExpr(n, [&] { return entry(random); });
  NullSpaceProjectionSolver solver;
  NullSpaceProjectionResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, secondary, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_Augmented(benchmark::State& state) {
  const int n = jointCount(state);
  const SampleProblem problem = sampleProblem(n);
  const TaskBlock extra = lastJointsTask(n, n - kProblemRows);
  AugmentedJacobianSolver solver;
  AugmentedJacobianResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, extra, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_DampedLeastSquares(benchmark::State& state) {
  const SampleProblem problem = sampleProblem(jointCount(state));
  DampedLeastSquaresSolver solver;
  DampedLeastSquaresResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_ConfigurationControl(benchmark::State& state) {
  const SampleProblem problem = sampleProblem(jointCount(state));
  TaskBlock orientation;
  OrientationTask(0.1).evaluate(problem.arm, problem.q, {}, orientation);
  ConfigurationControlSolver solver;
  ConfigurationControlResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, orientation, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void jointCounts(benchmark::internal::Benchmark* benchmark) {
  benchmark->ArgName("n")->Arg(3)->Arg(7)->Arg(20)->Arg(100);
}

BENCHMARK(BM_PseudoInverse)->Apply(jointCounts);
BENCHMARK(BM_RowRank)->Apply(jointCounts);
BENCHMARK(BM_NullSpace)->Apply(jointCounts);
BENCHMARK(BM_Augmented)->Apply(jointCounts);
BENCHMARK(BM_DampedLeastSquares)->Apply(jointCounts);
BENCHMARK(BM_ConfigurationControl)->Apply(jointCounts);

// -- Beyond chapter 2: each method at n = 3 and n = 20, to set beside BM_DampedLeastSquares
// at the same n. SNS is timed twice: with bounds the pseudo-inverse already keeps (one pass)
// and with bounds so tight that joints saturate until J W loses rank (its worst case).

// One secondary row, as the orientation or an obstacle task gives.
TaskBlock oneSecondaryRow(int n) {
  TaskBlock block;
  block.jacobian = Eigen::MatrixXd::Zero(1, n);
  block.jacobian(0, n - 1) = 1.0;
  block.jacobian(0, n - 2) = 1.0;
  block.desiredRate = Eigen::VectorXd::Constant(1, 0.2);
  block.weights = Eigen::VectorXd::Ones(1);
  return block;
}

// Both task-priority methods with lambda = 0.05 and one secondary row.
template <typename Solver, typename Options, typename Result>
void runPriority(benchmark::State& state) {
  const int n = jointCount(state);
  const SampleProblem problem = sampleProblem(n);
  const TaskBlock extra = oneSecondaryRow(n);
  Options options;
  options.lambda = 0.05;
  Solver solver(options);
  Result result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, extra, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_TaskPriority(benchmark::State& state) {
  runPriority<TaskPrioritySolver, TaskPriorityOptions, TaskPriorityResult>(state);
}

void BM_SingularityRobustPriority(benchmark::State& state) {
  runPriority<SingularityRobustPrioritySolver, SingularityRobustPriorityOptions,
              SingularityRobustPriorityResult>(state);
}

// The arm of the sample problem with limits (-4, 4) on every joint, so that each has a weight.
SampleProblem limitedProblem(int n) {
  SampleProblem problem = sampleProblem(n);
  for (Joint& joint : problem.arm.joints)
    joint.limits = JointLimits{-4.0, 4.0, 0.0};
  return problem;
}

// The solve with W given, as the other methods get their per-step inputs (the box of sns, the
// J_c of the priority methods) prepared; forming W is timed apart below.
void BM_WeightedLeastNorm(benchmark::State& state) {
  const SampleProblem problem = limitedProblem(jointCount(state));
  JointLimitWeights weights;
  computeJointLimitWeights(problem.arm, problem.q, nullptr, weights);
  WeightedLeastNormSolver solver;
  WeightedLeastNormResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, weights.weights, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

// W of Chan and Dubey from the posture, with the previous step's |dH/dq| to compare against.
void BM_JointLimitWeights(benchmark::State& state) {
  const SampleProblem problem = limitedProblem(jointCount(state));
  JointLimitWeights weights;
  computeJointLimitWeights(problem.arm, problem.q, nullptr, weights);
  const Eigen::VectorXd previous = 0.5 * weights.gradient.cwiseAbs();
  for (auto _ : state) {
    computeJointLimitWeights(problem.arm, problem.q, &previous, weights);
    benchmark::DoNotOptimize(weights.weights.data());
    benchmark::ClobberMemory();
  }
  if (!weights.ok())
    state.SkipWithError(weights.message.c_str());
}

void BM_SelectivelyDamped(benchmark::State& state) {
  const SampleProblem problem = sampleProblem(jointCount(state));
  SelectivelyDampedSolver solver;
  SelectivelyDampedResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void runSaturation(benchmark::State& state, double bound) {
  const int n = jointCount(state);
  const SampleProblem problem = sampleProblem(n);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(n, bound);
  const Eigen::VectorXd lower = -upper;
  SaturationInNullSpaceSolver solver;
  SaturationInNullSpaceResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, lower, upper, result);
    keep(result);
  }
  state.counters["passes"] = result.iterations;
  state.counters["saturated"] = static_cast<double>(result.saturatedJoints.size());
  skipUnlessSolved(state, result);
}

void BM_SaturationInNullSpace(benchmark::State& state) {
  runSaturation(state, 100.0);  // the pseudo-inverse fits: one pass
}

void BM_SaturationInNullSpaceWorstCase(benchmark::State& state) {
  runSaturation(state, 1e-4);  // every pass saturates one more joint until J W loses rank
}

void beyondJointCounts(benchmark::internal::Benchmark* benchmark) {
  benchmark->ArgName("n")->Arg(3)->Arg(20);
}

BENCHMARK(BM_TaskPriority)->Apply(beyondJointCounts);
BENCHMARK(BM_SingularityRobustPriority)->Apply(beyondJointCounts);
BENCHMARK(BM_WeightedLeastNorm)->Apply(beyondJointCounts);
BENCHMARK(BM_JointLimitWeights)->Apply(beyondJointCounts);
BENCHMARK(BM_SelectivelyDamped)->Apply(beyondJointCounts);
BENCHMARK(BM_SaturationInNullSpace)->Apply(beyondJointCounts);
BENCHMARK(BM_SaturationInNullSpaceWorstCase)->Apply(beyondJointCounts);

}  // namespace
}  // namespace redlab::bench
