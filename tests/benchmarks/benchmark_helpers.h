#pragma once
// What every solver benchmark does with its result.

#include <benchmark/benchmark.h>

#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab::bench {

// Stops the compiler from dropping a solve whose answer nobody reads.
inline void keep(const VelocitySolution& result) {
  benchmark::DoNotOptimize(result.jointRates.data());
  benchmark::ClobberMemory();
}

// A failed solve takes a different, shorter path, so its timing would mislead.
inline void skipUnlessSolved(benchmark::State& state, const VelocitySolution& result) {
  if (!result.ok())
    state.SkipWithError(result.message.c_str());
}

}  // namespace redlab::bench
