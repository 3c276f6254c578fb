#pragma once
// The allocation counter of the no-allocation tests: allocation_counter.cpp replaces the
// global allocation functions with counting ones (why this is a program of its own), and the
// tests count what a piece of work allocates with countAllocations().

#include <gtest/gtest.h>

namespace redlab::allocation {

/// Calls of operator new and of the malloc family between beginCounting() and endCounting().
struct AllocationCount {
  long operatorNew{0};
  long malloc{0};
};

/// Starts counting from zero.
void beginCounting();
/// Stops counting and returns what was counted since beginCounting().
AllocationCount endCounting();

/// What `work` allocates.
template <typename Work>
AllocationCount countAllocations(Work&& work) {
  beginCounting();
  work();
  return endCounting();
}

/// Repetitions of a measured piece of work.
inline constexpr int kMeasuredSolves = 100;

/// One warm-up call sizes every workspace and result; the measured calls must reuse them.
template <typename Solve>
void expectNoAllocationsAfterWarmUp(Solve&& solve) {
  solve();
  const AllocationCount count = countAllocations([&] {
    for (int i = 0; i < kMeasuredSolves; ++i)
      solve();
  });
  EXPECT_EQ(count.operatorNew, 0) << "operator new calls in " << kMeasuredSolves << " solves";
  EXPECT_EQ(count.malloc, 0) << "malloc-family calls in " << kMeasuredSolves << " solves";
}

}  // namespace redlab::allocation
