#include "redlab/solvers/damped_least_squares.h"

#include <cmath>
#include <stdexcept>

#include "solvers/solver_support.h"

namespace redlab {

DampedLeastSquaresSolver::DampedLeastSquaresSolver(DampedLeastSquaresOptions options) {
  setOptions(options);
}

void DampedLeastSquaresSolver::setOptions(const DampedLeastSquaresOptions& options) {
  if (!std::isfinite(options.lambda) || options.lambda < 0.0)
    throw std::invalid_argument("lambda must be a finite number >= 0");
  options_ = options;
}

void DampedLeastSquaresSolver::solve(const Eigen::MatrixXd& jacobian,
                                     const Eigen::VectorXd& taskRate,
                                     DampedLeastSquaresResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  detail::beginSolve(result, options_.computeSingularValues);
  if (detail::rejectNonFinite(jacobian, taskRate, result)) return;
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  if (options_.computeSingularValues) detail::computeSingularValues(probe_, jacobian, result);

  // (J^T J + l^2 I)^-1 J^T = J^T (J J^T + l^2 I)^-1: factor the m x m side.
  gram_.resize(m, m);
  gram_.noalias() = jacobian * jacobian.transpose();
  gram_.diagonal().array() += options_.lambda * options_.lambda;
  llt_.compute(gram_);
  if (llt_.info() != Eigen::Success || (options_.lambda == 0.0 && llt_.rcond() < 1e-12)) {
    detail::markFailed(result, SolveStatus::SingularMatrix,
                       "J J^T + lambda^2 I is singular: lambda = 0 at a singular posture", n, m);
    result.metSingularity = true;
    return;
  }
  multiplier_ = llt_.solve(taskRate);
  result.jointRates.resize(n);
  result.jointRates.noalias() = jacobian.transpose() * multiplier_;
  detail::computeTaskError(jacobian, taskRate, result);
  if (options_.keepMatrices)
    result.dampedInverse = jacobian.transpose() * llt_.solve(Eigen::MatrixXd::Identity(m, m));
}

DampedLeastSquaresResult DampedLeastSquaresSolver::solve(const Eigen::MatrixXd& jacobian,
                                                         const Eigen::VectorXd& taskRate) {
  DampedLeastSquaresResult result;
  solve(jacobian, taskRate, result);
  return result;
}

}  // namespace redlab
