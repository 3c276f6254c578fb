#include "redlab/methods/tasks/task_block.h"

#include <stdexcept>
#include <string>

#include "finite_values.h"

namespace redlab {

int TaskBlock::activeRows() const {
  if (!listsRows)
    return static_cast<int>((weights.array() > 0.0).count());
  int active = 0;
  for (int row : listedRows)
    active += weights[row] > 0.0;
  return active;
}

void TaskBlock::resize(int rows, int cols) {
  jacobian.setZero(rows, cols);
  desiredRate.setZero(rows);
  weights.setZero(rows);
  listsRows = false;
  listedRows.clear();
}

void TaskBlock::clearListedRows(int rows, int cols) {
  if (listsRows && this->rows() == rows && jacobian.cols() == cols) {
    for (int row : listedRows) {
      jacobian.row(row).setZero();
      desiredRate[row] = 0.0;
      weights[row] = 0.0;
    }
  } else {
    resize(rows, cols);
    listedRows.reserve(static_cast<std::size_t>(rows));
  }
  listsRows = true;
  listedRows.clear();
}

void checkTaskBlock(const TaskBlock& block, int cols) {
  // Built only for a message: every solve checks its blocks, and copying a stacked name such
  // as "obstacles + joint limits" would allocate on every step.
  const auto label = [&block] {
    return block.name.empty() ? std::string("additional task") : block.name;
  };
  if (block.rows() > 0 && block.jacobian.cols() != cols)
    throw std::invalid_argument(label() + ": J_c has " + std::to_string(block.jacobian.cols()) +
                                " columns, the arm has " + std::to_string(cols) + " joints");
  if (block.desiredRate.size() != block.rows() || block.weights.size() != block.rows())
    throw std::invalid_argument(label() +
                                ": J_c, z-dot^d and W_c must have the same number of rows");
  if (block.listsRows) {
    // The unlisted rows are zero by the block's promise; only the listed ones are read.
    int previous = -1;
    for (int row : block.listedRows) {
      if (row <= previous || row >= block.rows())
        throw std::invalid_argument(label() + ": listed row " + std::to_string(row + 1) +
                                    " is out of order or beyond the block's " +
                                    std::to_string(block.rows()) + " rows");
      if (!block.jacobian.row(row).allFinite())
        throw std::invalid_argument(label() + ": J_c is not finite");
      previous = row;
    }
  } else if (!detail::allFiniteValues(block.jacobian)) {
    throw std::invalid_argument(label() + ": J_c is not finite");
  }
  if (!detail::allFiniteValues(block.weights) || (block.weights.array() < 0.0).any())
    throw std::invalid_argument(label() + ": W_c entries must be finite numbers >= 0");
}

void stackTaskBlocks(const std::vector<TaskBlock>& blocks, int cols, TaskBlock& stacked) {
  int rows = 0;
  for (const TaskBlock& block : blocks) {
    checkTaskBlock(block, cols);
    rows += block.rows();
  }
  // The stacked block lists the rows its blocks may fill (all of a block that lists none), so
  // the rows of a sparse block that stay zero are neither copied nor read by the solvers.
  stacked.clearListedRows(rows, cols);
  stacked.name.clear();
  int row = 0;
  for (const TaskBlock& block : blocks) {
    const int k = block.rows();
    if (k == 0)
      continue;
    if (block.listsRows) {
      for (int i : block.listedRows) {
        stacked.jacobian.row(row + i) = block.jacobian.row(i);
        stacked.desiredRate[row + i] = block.desiredRate[i];
        stacked.weights[row + i] = block.weights[i];
        stacked.listedRows.push_back(row + i);
      }
    } else {
      stacked.jacobian.middleRows(row, k) = block.jacobian;
      stacked.desiredRate.segment(row, k) = block.desiredRate;
      stacked.weights.segment(row, k) = block.weights;
      for (int i = 0; i < k; ++i)
        stacked.listedRows.push_back(row + i);
    }
    if (!stacked.name.empty())
      stacked.name += " + ";
    stacked.name += block.name;
    row += k;
  }
}

TaskBlock stackTaskBlocks(const std::vector<TaskBlock>& blocks, int cols) {
  TaskBlock stacked;
  stackTaskBlocks(blocks, cols, stacked);
  return stacked;
}

}  // namespace redlab
