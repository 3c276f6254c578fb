// Cost of building J_e alone, the step every method repeats once per control cycle.

#include <benchmark/benchmark.h>

#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"

namespace redlab::bench {
namespace {

using samples::kProblemSpace;
using samples::SampleProblem;
using samples::sampleProblem;

void BM_EndEffectorJacobian(benchmark::State& state) {
  const SampleProblem problem = sampleProblem(static_cast<int>(state.range(0)));
  Eigen::MatrixXd jacobian;
  for (auto _ : state) {
    endEffectorJacobian(problem.arm, problem.q, kProblemSpace, jacobian);
    benchmark::DoNotOptimize(jacobian.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EndEffectorJacobian)->ArgName("n")->Arg(3)->Arg(7)->Arg(20)->Arg(100);

}  // namespace
}  // namespace redlab::bench
