// Whole control-cycle steps as the performance targets name them: J_e built from q and then
// resolved, and the SVD pseudo-inverse with every diagnostic matrix the GUI shows.

#include <benchmark/benchmark.h>

#include "benchmark_helpers.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/tasks/additional_task.h"
#include "sample_arms.h"

namespace redlab::bench {
namespace {

using samples::kProblemSpace;
using samples::prrProblem;
using samples::SampleProblem;
using samples::sampleProblem;

void jacobianAndDampedLeastSquares(benchmark::State& state, const SampleProblem& problem) {
  Eigen::MatrixXd jacobian;
  DampedLeastSquaresSolver solver;
  DampedLeastSquaresResult result;
  for (auto _ : state) {
    endEffectorJacobian(problem.arm, problem.q, kProblemSpace, jacobian);
    solver.solve(jacobian, problem.taskRate, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}

void BM_JacobianAndDampedLeastSquares_PRR(benchmark::State& state) {
  jacobianAndDampedLeastSquares(state, prrProblem());
}
BENCHMARK(BM_JacobianAndDampedLeastSquares_PRR);

void BM_JacobianAndDampedLeastSquares(benchmark::State& state) {
  jacobianAndDampedLeastSquares(state, sampleProblem(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_JacobianAndDampedLeastSquares)->ArgName("n")->Arg(20);

// The orientation row [0 1 1] does not depend on q, so it is evaluated once, as a controller
// that caches constant task blocks would.
void BM_JacobianAndConfigurationControl_PRR(benchmark::State& state) {
  const SampleProblem problem = prrProblem();
  TaskBlock orientation;
  OrientationTask(0.1).evaluate(problem.arm, problem.q, {}, orientation);
  Eigen::MatrixXd jacobian;
  ConfigurationControlSolver solver;
  ConfigurationControlResult result;
  for (auto _ : state) {
    endEffectorJacobian(problem.arm, problem.q, kProblemSpace, jacobian);
    solver.solve(jacobian, problem.taskRate, orientation, result);
    keep(result);
  }
  skipUnlessSolved(state, result);
}
BENCHMARK(BM_JacobianAndConfigurationControl_PRR);

void BM_PseudoInverseFullDiagnostics_PRR(benchmark::State& state) {
  const SampleProblem problem = prrProblem();
  PseudoInverseOptions options;
  options.keepMatrices = true;
  PseudoInverseSolver solver(options);
  PseudoInverseResult result;
  for (auto _ : state) {
    solver.solve(problem.jacobian, problem.taskRate, result);
    keep(result);
    benchmark::DoNotOptimize(result.pseudoInverse.data());
  }
  skipUnlessSolved(state, result);
}
BENCHMARK(BM_PseudoInverseFullDiagnostics_PRR);

}  // namespace
}  // namespace redlab::bench
