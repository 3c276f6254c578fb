// A block that lists its non-zero rows (TaskBlock::listsRows) is read as the same matrices as
// its dense copy: stacked, checked and solved the same, and a warm block forgets the rows of
// its last use.

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {
namespace {

// A listed block of `rows` x 3 with the given rows filled.
TaskBlock listedBlock(int rows, const std::vector<int>& filled, double scale) {
  TaskBlock block;
  block.name = "listed";
  block.clearListedRows(rows, 3);
  for (int row : filled) {
    block.jacobian.row(row) << scale * (row + 1), -scale, 0.5 * scale;
    block.desiredRate[row] = 0.1 * scale * row;
    block.weights[row] = 10.0 + row;
    block.listedRows.push_back(row);
  }
  return block;
}

TaskBlock denseCopy(TaskBlock block) {
  block.listsRows = false;
  block.listedRows.clear();
  return block;
}

TaskBlock denseBlock() {
  TaskBlock block;
  block.name = "dense";
  block.resize(2, 3);
  block.jacobian << 1.0, 2.0, 3.0, -1.0, 0.5, 0.25;
  block.desiredRate << 0.2, -0.1;
  block.weights << 1.0, 0.0;
  return block;
}

void expectSameRows(const TaskBlock& a, const TaskBlock& b) {
  EXPECT_EQ(a.jacobian, b.jacobian);
  EXPECT_EQ(a.desiredRate, b.desiredRate);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.activeRows(), b.activeRows());
}

TEST(TaskBlockRows, StacksAsItsDenseCopyAndListsTheRowsItCopied) {
  const TaskBlock listed = listedBlock(50, {3, 17, 42}, 1.0);
  TaskBlock stacked;
  stackTaskBlocks({denseBlock(), listed}, 3, stacked);
  const TaskBlock reference = stackTaskBlocks({denseBlock(), denseCopy(listed)}, 3);
  expectSameRows(stacked, reference);
  EXPECT_EQ(stacked.name, "dense + listed");
  EXPECT_TRUE(stacked.listsRows);
  EXPECT_EQ(stacked.listedRows, (std::vector<int>{0, 1, 5, 19, 44}));
}

TEST(TaskBlockRows, AWarmBlockZeroesTheRowsOfItsLastUse) {
  TaskBlock stacked;
  stackTaskBlocks({denseBlock(), listedBlock(50, {3, 17, 42}, 1.0)}, 3, stacked);
  const TaskBlock next = listedBlock(50, {4, 17}, -2.0);
  stackTaskBlocks({denseBlock(), next}, 3, stacked);
  expectSameRows(stacked, stackTaskBlocks({denseBlock(), denseCopy(next)}, 3));

  TaskBlock block = listedBlock(50, {3, 17, 42}, 1.0);
  block.clearListedRows(50, 3);
  EXPECT_TRUE(block.listedRows.empty());
  EXPECT_EQ(block.jacobian.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(block.weights.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(block.desiredRate.cwiseAbs().maxCoeff(), 0.0);
}

TEST(TaskBlockRows, ConfigurationControlSolvesItAsItsDenseCopy) {
  const Eigen::MatrixXd jacobian =
      (Eigen::MatrixXd(2, 3) << 1.0, 0.7, 0.2, 0.0, 1.0, 0.6).finished();
  const Eigen::VectorXd taskRate = Eigen::Vector2d(0.1, -0.2);
  const TaskBlock listed = listedBlock(40, {2, 9, 30}, 0.3);
  ConfigurationControlSolver solver;
  ConfigurationControlResult sparse;
  ConfigurationControlResult dense;
  solver.solve(jacobian, taskRate, listed, sparse);
  solver.solve(jacobian, taskRate, denseCopy(listed), dense);
  ASSERT_TRUE(sparse.ok()) << sparse.message;
  EXPECT_EQ(sparse.activeTaskRows, 3);
  EXPECT_EQ(sparse.activeTaskRows, dense.activeTaskRows);
  EXPECT_LE((sparse.jointRates - dense.jointRates).cwiseAbs().maxCoeff(), 1e-15);
  ASSERT_EQ(sparse.extraError.size(), 40);
  EXPECT_LE((sparse.extraError - dense.extraError).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(TaskBlockRows, ACheckNamesAListedRowThatIsOutOfOrderOrBeyondTheBlock) {
  TaskBlock block = listedBlock(5, {1, 3}, 1.0);
  block.listedRows = {3, 1};
  try {
    checkTaskBlock(block, 3);
    FAIL() << "an unordered list was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("listed row 2"), std::string::npos) << error.what();
  }
  block.listedRows = {1, 7};
  EXPECT_THROW(checkTaskBlock(block, 3), std::invalid_argument);
  block.listedRows = {1, 3};
  block.jacobian(3, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(checkTaskBlock(block, 3), std::invalid_argument);
}

}  // namespace
}  // namespace redlab
