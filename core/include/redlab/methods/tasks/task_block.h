#pragma once
/// \file
/// The rows an additional task contributes: z-dot = J_c q-dot (Eq. 2.33, 2.56).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace redlab {

/// One additional task evaluated at a posture: its Jacobian J_c (k x n), the desired rate
/// z-dot^d (k) and the diagonal of its weight W_c (k). A zero weight marks an inactive row
/// (a part-time task, Sec. 2.2.2.2); configuration control ignores such rows.
struct TaskBlock {
  std::string name{};
  Eigen::MatrixXd jacobian{};
  Eigen::VectorXd desiredRate{};
  Eigen::VectorXd weights{};
  /// When set, every row not in `listedRows` is zero in J_c, z-dot^d and W_c, so that the
  /// stacking and the solvers may skip it: a task with one row per (obstacle, link) pair has
  /// thousands of rows of which a handful are ever non-zero. Unset, any row may be non-zero.
  bool listsRows{false};
  std::vector<int> listedRows{};  ///< Ascending, distinct, within 0 ... rows() - 1.

  int rows() const { return static_cast<int>(jacobian.rows()); }
  /// Number of rows with a positive weight.
  int activeRows() const;
  /// Sets the block to k x n zeros (weights zero), reusing storage when the size matches. The
  /// block then lists no rows (listsRows is false).
  void resize(int rows, int cols);
  /// Starts a listed block of k x n: zeros, with an empty list reserved for every row. A block
  /// that has this size and lists its rows already only zeroes the rows it listed, so a warm
  /// block costs what it held rather than k x n and allocates nothing.
  void clearListedRows(int rows, int cols);
  /// Calls visit(i) for every row i that may be non-zero, in ascending order.
  template <typename Visit>
  void forEachRow(Visit&& visit) const {
    if (listsRows) {
      for (int row : listedRows)
        visit(row);
    } else {
      for (int row = 0; row < rows(); ++row)
        visit(row);
    }
  }
};

/// Stacks the blocks' rows in order into one block (J_c, z-dot^d and W_c of Eq. 2.36 / 2.59).
/// Every block must have `cols` columns; throws std::invalid_argument otherwise.
TaskBlock stackTaskBlocks(const std::vector<TaskBlock>& blocks, int cols);
/// As above, into `stacked`, reusing its storage when the total size is unchanged.
void stackTaskBlocks(const std::vector<TaskBlock>& blocks, int cols, TaskBlock& stacked);

/// Throws std::invalid_argument unless the block's parts have consistent sizes, `cols`
/// columns, a finite J_c and finite non-negative weights. A non-finite z-dot^d is left to the
/// solvers, which report it as SolveStatus::InvalidInput.
void checkTaskBlock(const TaskBlock& block, int cols);

}  // namespace redlab
