#include "redlab/solvers/row_rank_pseudo_inverse.h"

#include "solvers/solver_support.h"

namespace redlab {

RowRankPseudoInverseSolver::RowRankPseudoInverseSolver(RowRankOptions options)
    : options_(options) {}

void RowRankPseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian,
                                       const Eigen::VectorXd& taskRate, RowRankResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  detail::beginSolve(result, options_.computeSingularValues);
  if (detail::rejectNonFinite(jacobian, taskRate, result)) return;
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  if (options_.computeSingularValues) detail::computeSingularValues(probe_, jacobian, result);

  gram_.resize(m, m);
  gram_.noalias() = jacobian * jacobian.transpose();
  llt_.compute(gram_);
  const bool factored = llt_.info() == Eigen::Success;
  result.reciprocalCondition = factored ? llt_.rcond() : 0.0;
  if (!factored || result.reciprocalCondition < options_.reciprocalConditionLimit) {
    detail::markFailed(result, SolveStatus::SingularMatrix,
                       "J J^T is singular (J_e has lost row rank); Eq. 2.18 does not apply here, "
                       "use the SVD pseudo-inverse or damped least squares",
                       n, m);
    result.metSingularity = true;
    return;
  }
  multiplier_ = llt_.solve(taskRate);
  result.jointRates.resize(n);
  result.jointRates.noalias() = jacobian.transpose() * multiplier_;
  detail::computeTaskError(jacobian, taskRate, result);
  if (options_.keepMatrices)
    result.pseudoInverse = jacobian.transpose() * llt_.solve(Eigen::MatrixXd::Identity(m, m));
}

RowRankResult RowRankPseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian,
                                                const Eigen::VectorXd& taskRate) {
  RowRankResult result;
  solve(jacobian, taskRate, result);
  return result;
}

}  // namespace redlab
