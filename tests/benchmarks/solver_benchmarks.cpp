// One velocity solve per method on a prepared J_e, with the solver and result reused as a
// controller reuses them, so the figures are the per-cycle cost without allocation.

#include <random>

#include <benchmark/benchmark.h>

#include "benchmark_helpers.h"
#include "redlab/solvers/augmented_jacobian.h"
#include "redlab/solvers/configuration_control.h"
#include "redlab/solvers/damped_least_squares.h"
#include "redlab/solvers/null_space_projection.h"
#include "redlab/solvers/pseudo_inverse.h"
#include "redlab/solvers/row_rank_pseudo_inverse.h"
#include "redlab/tasks/additional_task.h"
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

}  // namespace
}  // namespace redlab::bench
