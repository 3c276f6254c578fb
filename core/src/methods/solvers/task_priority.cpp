#include "redlab/methods/solvers/task_priority.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "methods/solvers/solver_support.h"
#include "methods/solvers/two_row_inverse.h"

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

// The planar position task (m = 2) with one secondary row c (row `row` of J_c), in three passes
// over the columns: the sums of twoRowPrioritySums(); J^+ x-dot = J^T (W x-dot) with W = U diag(1 /
// sigma^2) U^T together with r = c P = c - (J^T W J c^T)^T, without the n x n projector; and q-dot
// = J^+ x-dot + r^T (z-dot - c J^+ x-dot) / (r r^T + lambda^2) together with its task error (lambda
// = 0: r^T / |r|^2 when |r| passes the tolerance, else 0). c J^+ x-dot is (J c^T)^T (W x-dot), from
// the first pass's sums. False when J is declined by TwoRowInverse or a rate is not finite; then
// nothing in `result` may be used.
template <int N>
bool solvePriorityTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                          const TaskBlock& extra, int row, const TaskPriorityOptions& options,
                          TaskPriorityResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  result.secondaryRows = 1;
  const double secondaryRate = extra.desiredRate[row];
  const detail::TaskRowMap<N> secondary = detail::taskRow<N>(extra, row);
  detail::TwoRowInverse<N> main;
  detail::TwoRowPrioritySums sums;
  if (!detail::beginSecondaryTwoRows(rows, taskRate, secondary, secondaryRate,
                                     options.rankTolerance, main, sums, result))
    return false;
  const Eigen::Matrix2d inverse = main.inverseGram(0.0);
  const Eigen::Vector2d rate(taskRate[0], taskRate[1]);
  const Eigen::Vector2d multiplier = inverse * rate;  // J^+ x-dot = J^T multiplier
  result.particularRate.resize(n);
  detail::FixedVectorMap<N> particular(result.particularRate.data(), n);
  result.jointRates.resize(n);
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  const Eigen::Vector2d back = inverse * sums.onRows;
  double squared = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double top = rows(0, j);
    const double bottom = rows(1, j);
    particular[j] = top * multiplier[0] + bottom * multiplier[1];
    const double reduced = secondary[j] - (top * back[0] + bottom * back[1]);
    squared += reduced * reduced;
  }
  result.secondaryRank =
      detail::singleRowKept(squared, sums.squaredRow, n, options.rankTolerance) ? 1 : 0;
  result.secondaryFullRank = result.secondaryRank == 1;
  const double lambda = options.lambda;
  const double gain = lambda > 0.0                ? 1.0 / (squared + lambda * lambda)
                      : result.secondaryRank == 1 ? 1.0 / squared
                                                  : 0.0;
  const double step = gain * (secondaryRate - sums.onRows.dot(multiplier));
  double error0 = -rate[0];
  double error1 = -rate[1];
  for (Eigen::Index j = 0; j < n; ++j) {
    // r_j formed again rather than kept: a store and a load cost more than two products.
    const double reduced = secondary[j] - (rows(0, j) * back[0] + rows(1, j) * back[1]);
    const double value = particular[j] + step * reduced;
    rates[j] = value;
    error0 += rows(0, j) * value;
    error1 += rows(1, j) * value;
  }
  result.taskError.resize(2);
  result.taskError << error0, error1;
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
  if (row == -1 && !options_.keepMatrices &&
      detail::solveMainTaskTwoRows(jacobian, taskRate, options_.rankTolerance, 0.0,
                                   result.particularRate, result))
    return;
  if (row >= 0 && !options_.keepMatrices) {
    const bool solved =
        n == 3 ? solvePriorityTwoRows<3>(jacobian, taskRate, extra, row, options_, result)
               : solvePriorityTwoRows<Eigen::Dynamic>(jacobian, taskRate, extra, row, options_,
                                                      result);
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
