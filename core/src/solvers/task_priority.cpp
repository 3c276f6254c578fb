#include "redlab/solvers/task_priority.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers/solver_support.h"
#include "solvers/two_row_inverse.h"

namespace redlab {
namespace {

// The `pinv` tolerance max(rows, cols) sigma_max epsilon, with the scale of J_c for sigma_max:
// J_c P is never larger than J_c, and where the projection cancels it to rounding (Example
// 2.3 at q2 = pi/2) its own sigma_max is rounding too, against which the rest would count as
// full rank and be inverted to 1e15.
double projectedTolerance(const Eigen::MatrixXd& taskJacobian, double given) {
  if (given >= 0.0)
    return given;
  const double size = static_cast<double>(std::max(taskJacobian.rows(), taskJacobian.cols()));
  return size * taskJacobian.norm() * std::numeric_limits<double>::epsilon();
}

// The planar position task (m = 2) with at most one secondary row c (row `row` of J_c; -1:
// none), in fixed-size arithmetic: J^+ x-dot = J^T (W x-dot) with W = U diag(1 / sigma^2)
// U^T, the row r = c P = c - (J^T W J c^T)^T without the n x n projector, and its inverse
// r^T / (r r^T + lambda^2) (lambda = 0: r^T / |r|^2 when |r| passes the tolerance, else 0).
// False when J is declined by TwoRowInverse or a rate is not finite; then nothing in `result`
// may be used. `projected` is the n-entry workspace for r.
template <int N>
bool solvePriorityTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                          const TaskBlock& extra, int row, const TaskPriorityOptions& options,
                          Eigen::VectorXd& projected, TaskPriorityResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  detail::TwoRowInverse<N> main;
  const double secondaryRate = row >= 0 ? extra.desiredRate[row] : 0.0;
  if (!detail::beginPriorityTwoRows(rows, taskRate, secondaryRate, options.rankTolerance, 0.0, main,
                                    result.particularRate, result))
    return false;
  const Eigen::Map<const Eigen::Matrix<double, N, 1>> particular(result.particularRate.data(), n);
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  result.secondaryRows = row >= 0 ? 1 : 0;
  result.secondaryRank = 0;
  result.secondaryFullRank = true;
  if (row >= 0) {
    const detail::TaskRowMap<N> secondary = detail::taskRow<N>(extra, row);
    projected.resize(n);
    detail::FixedVectorMap<N> reduced(projected.data(), n);
    // One pass over the (strided) row for J c^T, |c|^2 and c J^+ x-dot, one for r and |r|^2:
    // for these lengths the passes, not the arithmetic, are the cost.
    double along0 = 0.0;
    double along1 = 0.0;
    double squaredRow = 0.0;
    double onParticular = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double entry = secondary[j];
      reduced[j] = entry;
      along0 += rows(0, j) * entry;
      along1 += rows(1, j) * entry;
      squaredRow += entry * entry;
      onParticular += entry * particular[j];
    }
    const Eigen::Vector2d back = main.inverseGram(0.0) * Eigen::Vector2d(along0, along1);
    double squared = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      reduced[j] -= rows(0, j) * back[0] + rows(1, j) * back[1];
      squared += reduced[j] * reduced[j];
    }
    // projectedTolerance() of the one row: max(1, n) |c| epsilon.
    const double tolerance = options.rankTolerance >= 0.0
                                 ? options.rankTolerance
                                 : static_cast<double>(n) * std::sqrt(squaredRow) *
                                       std::numeric_limits<double>::epsilon();
    result.secondaryRank = std::sqrt(squared) > tolerance ? 1 : 0;
    result.secondaryFullRank = result.secondaryRank == 1;
    const double lambda = options.lambda;
    const double gain = lambda > 0.0                ? 1.0 / (squared + lambda * lambda)
                        : result.secondaryRank == 1 ? 1.0 / squared
                                                    : 0.0;
    rates += (gain * (secondaryRate - onParticular)) * reduced;
  }
  detail::twoRowTaskError(rows, taskRate, result);
  return true;
}

}  // namespace

TaskPrioritySolver::TaskPrioritySolver(TaskPriorityOptions options) {
  setOptions(options);
}

void TaskPrioritySolver::setOptions(const TaskPriorityOptions& options) {
  detail::checkLambda(options.lambda, "the lambda of priority");
  options_ = options;
}

void TaskPrioritySolver::solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                               const TaskBlock& extra, TaskPriorityResult& result) {
  const int n = static_cast<int>(jacobian.cols());
  result.secondaryRows = 0;
  result.secondaryRank = 0;
  result.secondaryFullRank = true;
  const int row = detail::beginTwoRowPrioritySolve(jacobian, taskRate, extra, result);
  if (row >= -1 && !options_.keepMatrices) {
    const bool solved = n == 3 ? solvePriorityTwoRows<3>(jacobian, taskRate, extra, row, options_,
                                                         correction_, result)
                               : solvePriorityTwoRows<Eigen::Dynamic>(
                                     jacobian, taskRate, extra, row, options_, correction_, result);
    if (solved)
      return;
  }

  if (!detail::beginPrioritySolve(jacobian, taskRate, extra, result, activeJacobian_, activeRate_))
    return;
  const int k = static_cast<int>(activeJacobian_.rows());
  result.secondaryRows = k;
  detail::factorForResult(main_, jacobian, options_.rankTolerance, result);
  main_.apply(taskRate, 0.0, result.particularRate);
  result.jointRates = result.particularRate;
  if (k > 0) {
    // The secondary task acts only through P: (J_c P)_lambda (z-dot - J_c J^+ x-dot). J_c P =
    // J_c - (J_c v_i) v_i^T over the kept directions, without the n x n projector.
    projectedTask_ = activeJacobian_;
    main_.projectRows(projectedTask_);
    secondary_.compute(projectedTask_, projectedTolerance(activeJacobian_, options_.rankTolerance));
    result.secondaryRank = secondary_.rank();
    result.secondaryFullRank = secondary_.rank() == k;
    residual_ = activeRate_;
    residual_.noalias() -= activeJacobian_ * result.particularRate;
    secondary_.apply(residual_, options_.lambda, correction_);
    result.jointRates += correction_;
  }
  detail::computeTaskError(jacobian, taskRate, result);

  if (options_.keepMatrices) {
    main_.inverse(0.0, result.pseudoInverse);
    main_.nullProjector(result.projector);
    result.projectedTask = k > 0 ? projectedTask_ : Eigen::MatrixXd(0, n);
    if (k > 0)
      secondary_.inverse(options_.lambda, result.projectedInverse);
    else
      result.projectedInverse.resize(n, 0);
  }
}

}  // namespace redlab
