// TaskBlock, the (J_c, z-dot^d, W_c) an additional task contributes (Eq. 2.33, 2.56): stacking
// blocks into the one block of Eq. 2.36 / 2.59 (stackTaskBlocks) and the checks every solver
// applies to a block (checkTaskBlock).

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/methods/tasks/task_block.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using samples::matricesNear;

using checks::kInf;
using checks::kNaN;
constexpr int kCols = 5;
/// The checks' messages name the block, so that a user knows which task is at fault.
constexpr char kName[] = "my task";

/// A named block of `rows` random rows with weights in [0, 3].
TaskBlock randomBlock(std::mt19937& rng, const std::string& name, int rows, int cols = kCols) {
  TaskBlock block;
  block.name = name;
  block.jacobian = samples::randomMatrix(rng, rows, cols);
  block.desiredRate = samples::randomVector(rng, rows);
  block.weights = samples::randomVector(rng, rows, 0.0, 3.0);
  return block;
}

/// Succeeds when `call` throws std::invalid_argument whose message contains `part`.
template <typename Call>
::testing::AssertionResult throwsInvalidArgument(Call&& call, const std::string& part) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).find(part) == std::string::npos)
      return ::testing::AssertionFailure()
             << "message '" << error.what() << "' lacks '" << part << "'";
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no std::invalid_argument";
}

// --- TaskBlock itself -----------------------------------------------------------------------

TEST(TaskBlockResize, GivesZerosOfTheRequestedSize) {
  std::mt19937 rng(1);
  TaskBlock block = randomBlock(rng, "old", 3);
  block.resize(4, 2);
  EXPECT_EQ(block.rows(), 4);
  EXPECT_EQ(block.jacobian.cols(), 2);
  EXPECT_TRUE(samples::allZero(block.jacobian));
  EXPECT_TRUE(samples::allZero(block.desiredRate));
  EXPECT_TRUE(samples::allZero(block.weights));
  EXPECT_EQ(block.desiredRate.size(), 4);
  EXPECT_EQ(block.weights.size(), 4);
  EXPECT_EQ(block.activeRows(), 0);
}

TEST(TaskBlockActiveRows, CountsThePositiveWeights) {
  TaskBlock block;
  block.resize(5, 2);
  block.weights << 0.0, 2.0, 0.0, 1e-300, 7.0;
  EXPECT_EQ(block.activeRows(), 3);
  EXPECT_EQ(TaskBlock{}.activeRows(), 0);
}

// --- stackTaskBlocks ------------------------------------------------------------------------

TEST(StackTaskBlocks, PutsTheRowsInTheOrderOfTheBlocks) {
  std::mt19937 rng(2);
  const std::vector<TaskBlock> blocks = {randomBlock(rng, "first", 2), randomBlock(rng, "none", 0),
                                         randomBlock(rng, "third", 3), randomBlock(rng, "last", 1)};
  const TaskBlock stacked = stackTaskBlocks(blocks, kCols);
  ASSERT_EQ(stacked.rows(), 6);
  ASSERT_EQ(stacked.jacobian.cols(), kCols);
  ASSERT_EQ(stacked.desiredRate.size(), 6);
  ASSERT_EQ(stacked.weights.size(), 6);
  int row = 0;
  for (const TaskBlock& block : blocks) {
    SCOPED_TRACE(block.name);
    const int k = block.rows();
    EXPECT_TRUE(matricesNear(stacked.jacobian.middleRows(row, k), block.jacobian, 0.0));
    EXPECT_TRUE(matricesNear(stacked.desiredRate.segment(row, k), block.desiredRate, 0.0));
    EXPECT_TRUE(matricesNear(stacked.weights.segment(row, k), block.weights, 0.0));
    row += k;
  }
  // The label names the blocks that contributed rows, in order (here all but "none").
  EXPECT_EQ(stacked.name, "first + third + last");
  EXPECT_NO_THROW(checkTaskBlock(stacked, kCols));
}

TEST(StackTaskBlocks, OfNothingIsAnEmptyBlockWithTheColumns) {
  std::mt19937 rng(3);
  for (const std::vector<TaskBlock>& blocks :
       {std::vector<TaskBlock>{}, std::vector<TaskBlock>{randomBlock(rng, "empty", 0)}}) {
    const TaskBlock stacked = stackTaskBlocks(blocks, kCols);
    EXPECT_EQ(stacked.rows(), 0);
    EXPECT_EQ(stacked.jacobian.cols(), kCols);
    EXPECT_EQ(stacked.desiredRate.size(), 0);
    EXPECT_EQ(stacked.weights.size(), 0);
    EXPECT_EQ(stacked.activeRows(), 0);
  }
}

TEST(StackTaskBlocks, ReusesTheStorageWhenTheTotalSizeIsUnchanged) {
  std::mt19937 rng(4);
  TaskBlock stacked;
  stackTaskBlocks({randomBlock(rng, "a", 2), randomBlock(rng, "b", 3)}, kCols, stacked);
  const double* jacobian = stacked.jacobian.data();
  const double* rates = stacked.desiredRate.data();
  const double* weights = stacked.weights.data();
  // Five rows again, split differently, and then as a single block.
  for (const std::vector<TaskBlock>& blocks :
       {std::vector<TaskBlock>{randomBlock(rng, "c", 4), randomBlock(rng, "d", 1)},
        std::vector<TaskBlock>{randomBlock(rng, "e", 5)}}) {
    stackTaskBlocks(blocks, kCols, stacked);
    EXPECT_EQ(stacked.jacobian.data(), jacobian);
    EXPECT_EQ(stacked.desiredRate.data(), rates);
    EXPECT_EQ(stacked.weights.data(), weights);
    const TaskBlock fresh = stackTaskBlocks(blocks, kCols);
    EXPECT_EQ(stacked.name, fresh.name);
    EXPECT_TRUE(matricesNear(stacked.jacobian, fresh.jacobian, 0.0));
    EXPECT_TRUE(matricesNear(stacked.desiredRate, fresh.desiredRate, 0.0));
    EXPECT_TRUE(matricesNear(stacked.weights, fresh.weights, 0.0));
  }
}

TEST(StackTaskBlocks, ResizesWhenTheTotalSizeChanges) {
  std::mt19937 rng(5);
  TaskBlock stacked;
  stackTaskBlocks({randomBlock(rng, "a", 4), randomBlock(rng, "b", 3)}, kCols, stacked);
  const std::vector<TaskBlock> fewer = {randomBlock(rng, "c", 2)};
  stackTaskBlocks(fewer, kCols, stacked);
  EXPECT_EQ(stacked.rows(), 2);
  EXPECT_EQ(stacked.name, "c");
  EXPECT_TRUE(matricesNear(stacked.jacobian, fewer[0].jacobian, 0.0));
  EXPECT_TRUE(matricesNear(stacked.weights, fewer[0].weights, 0.0));
  // The same rows for a different number of joints.
  const std::vector<TaskBlock> wider = {randomBlock(rng, "d", 2, kCols + 2)};
  stackTaskBlocks(wider, kCols + 2, stacked);
  EXPECT_EQ(stacked.jacobian.cols(), kCols + 2);
  EXPECT_TRUE(matricesNear(stacked.jacobian, wider[0].jacobian, 0.0));
}

TEST(StackTaskBlocks, ThrowsForAnyBadBlock) {
  std::mt19937 rng(6);
  const TaskBlock good = randomBlock(rng, "good", 2);
  TaskBlock wide = randomBlock(rng, "wide", 2, kCols + 1);
  TaskBlock shortRate = randomBlock(rng, "short rate", 3);
  shortRate.desiredRate.conservativeResize(2);
  TaskBlock notFinite = randomBlock(rng, "not finite", 2);
  notFinite.jacobian(1, 1) = kInf;
  TaskBlock negative = randomBlock(rng, "negative", 2);
  negative.weights[0] = -0.5;
  for (const TaskBlock& bad : {wide, shortRate, notFinite, negative}) {
    SCOPED_TRACE(bad.name);
    // Wherever the bad block is in the list.
    for (const std::vector<TaskBlock>& blocks :
         {std::vector<TaskBlock>{bad}, std::vector<TaskBlock>{good, bad},
          std::vector<TaskBlock>{bad, good}}) {
      EXPECT_TRUE(throwsInvalidArgument([&] { stackTaskBlocks(blocks, kCols); }, bad.name));
      TaskBlock stacked;
      EXPECT_TRUE(
          throwsInvalidArgument([&] { stackTaskBlocks(blocks, kCols, stacked); }, bad.name));
    }
  }
}

// --- checkTaskBlock -------------------------------------------------------------------------

TEST(CheckTaskBlock, AcceptsAConsistentBlockAndTheEmptyBlock) {
  std::mt19937 rng(7);
  TaskBlock block = randomBlock(rng, kName, 3);
  EXPECT_NO_THROW(checkTaskBlock(block, kCols));
  block.weights.setZero();  // inactive rows are still rows
  EXPECT_NO_THROW(checkTaskBlock(block, kCols));
  // TaskBlock{} is "no additional task" for any number of joints.
  for (int cols : {0, 1, kCols, 30})
    EXPECT_NO_THROW(checkTaskBlock(TaskBlock{}, cols)) << cols;
}

TEST(CheckTaskBlock, ThrowsWhenThePartsDisagreeInSize) {
  std::mt19937 rng(8);
  const TaskBlock good = randomBlock(rng, kName, 3);
  for (Eigen::Index rateSize : {0, 2, 4}) {
    TaskBlock bad = good;
    bad.desiredRate = Eigen::VectorXd::Zero(rateSize);
    EXPECT_TRUE(throwsInvalidArgument([&] { checkTaskBlock(bad, kCols); }, kName)) << rateSize;
  }
  for (Eigen::Index weightSize : {0, 2, 4}) {
    TaskBlock bad = good;
    bad.weights = Eigen::VectorXd::Ones(weightSize);
    EXPECT_TRUE(throwsInvalidArgument([&] { checkTaskBlock(bad, kCols); }, kName)) << weightSize;
  }
  // Rates and weights without J_c rows.
  TaskBlock noJacobian;
  noJacobian.desiredRate = Eigen::VectorXd::Zero(2);
  noJacobian.weights = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(checkTaskBlock(noJacobian, kCols), std::invalid_argument);
}

TEST(CheckTaskBlock, ThrowsForTheWrongNumberOfColumns) {
  std::mt19937 rng(9);
  for (int cols : {0, kCols - 1, kCols + 1, 2 * kCols}) {
    const TaskBlock block = randomBlock(rng, kName, 2, cols);
    EXPECT_TRUE(throwsInvalidArgument([&] { checkTaskBlock(block, kCols); }, kName)) << cols;
  }
}

TEST(CheckTaskBlock, ThrowsForANonFiniteJacobian) {
  std::mt19937 rng(10);
  for (double value : {kNaN, kInf, -kInf}) {
    TaskBlock block = randomBlock(rng, kName, 3);
    block.jacobian(2, kCols - 1) = value;
    EXPECT_TRUE(throwsInvalidArgument([&] { checkTaskBlock(block, kCols); }, kName)) << value;
  }
}

TEST(CheckTaskBlock, ThrowsForNegativeOrNonFiniteWeights) {
  std::mt19937 rng(11);
  for (double value : {-1e-12, -2.0, kNaN, kInf, -kInf}) {
    TaskBlock block = randomBlock(rng, kName, 3);
    block.weights[1] = value;
    EXPECT_TRUE(throwsInvalidArgument([&] { checkTaskBlock(block, kCols); }, kName)) << value;
  }
}

TEST(CheckTaskBlock, NamesAnUnnamedBlockAdditionalTask) {
  TaskBlock block;
  block.resize(1, kCols);
  block.weights[0] = -1.0;
  EXPECT_TRUE(throwsInvalidArgument([&] { checkTaskBlock(block, kCols); }, "additional task"));
}

TEST(CheckTaskBlock, LeavesANonFiniteDesiredRateToTheSolvers) {
  // The solvers report it as SolveStatus::InvalidInput instead of throwing.
  std::mt19937 rng(12);
  for (double value : {kNaN, kInf, -kInf}) {
    TaskBlock block = randomBlock(rng, kName, 3);
    block.desiredRate[0] = value;
    EXPECT_NO_THROW(checkTaskBlock(block, kCols)) << value;
    EXPECT_NO_THROW(stackTaskBlocks({block}, kCols)) << value;
  }
}

}  // namespace
}  // namespace redlab
