#include "redlab/methods/tasks/task_block.h"

#include <stdexcept>

#include "finite_values.h"

namespace redlab {

int TaskBlock::activeRows() const {
  return static_cast<int>((weights.array() > 0.0).count());
}

void TaskBlock::resize(int rows, int cols) {
  jacobian.setZero(rows, cols);
  desiredRate.setZero(rows);
  weights.setZero(rows);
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
  if (!detail::allFiniteValues(block.jacobian))
    throw std::invalid_argument(label() + ": J_c is not finite");
  if (!detail::allFiniteValues(block.weights) || (block.weights.array() < 0.0).any())
    throw std::invalid_argument(label() + ": W_c entries must be finite numbers >= 0");
}

void stackTaskBlocks(const std::vector<TaskBlock>& blocks, int cols, TaskBlock& stacked) {
  int rows = 0;
  for (const TaskBlock& block : blocks) {
    checkTaskBlock(block, cols);
    rows += block.rows();
  }
  if (stacked.rows() != rows || stacked.jacobian.cols() != cols)
    stacked.resize(rows, cols);
  stacked.name.clear();
  int row = 0;
  for (const TaskBlock& block : blocks) {
    const int k = block.rows();
    if (k == 0)
      continue;
    stacked.jacobian.middleRows(row, k) = block.jacobian;
    stacked.desiredRate.segment(row, k) = block.desiredRate;
    stacked.weights.segment(row, k) = block.weights;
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
