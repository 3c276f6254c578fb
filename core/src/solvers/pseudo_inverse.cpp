#include "redlab/solvers/pseudo_inverse.h"

#include "solvers/solver_support.h"

namespace redlab {

PseudoInverseSolver::PseudoInverseSolver(PseudoInverseOptions options) : options_(options) {}

void PseudoInverseSolver::setOptions(const PseudoInverseOptions& options) { options_ = options; }

void PseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                PseudoInverseResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  detail::beginSolve(result, true);
  if (detail::rejectNonFinite(jacobian, taskRate, result)) return;
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());

  // Thin factors suffice for q-dot; the full ones are only needed to show u and v.
  const unsigned int factors = options_.keepMatrices ? (Eigen::ComputeFullU | Eigen::ComputeFullV)
                                                     : (Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd_.compute(jacobian, factors);
  result.singularValues = svd_.singularValues();
  detail::setRankFromSingularValues(result, m, n, options_.rankTolerance, &result.tolerance);

  // q-dot = sum_{i<=m'} v_i (u_i^T x-dot) / sigma_i  (Eq. 2.17 applied to x-dot).
  const auto& u = svd_.matrixU();
  const auto& v = svd_.matrixV();
  const int rank = result.rank;
  projected_.resize(rank);
  projected_.noalias() = u.leftCols(rank).transpose() * taskRate;
  projected_.array() /= result.singularValues.head(rank).array();
  result.jointRates.resize(n);
  result.jointRates.noalias() = v.leftCols(rank) * projected_;
  detail::computeTaskError(jacobian, taskRate, result);

  if (options_.keepMatrices) {
    result.u = u;
    result.v = v;
    result.pseudoInverse.setZero(n, m);
    for (int i = 0; i < rank; ++i)
      result.pseudoInverse.noalias() +=
          v.col(i) * u.col(i).transpose() / result.singularValues[i];
  }
}

PseudoInverseResult PseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian,
                                               const Eigen::VectorXd& taskRate) {
  PseudoInverseResult result;
  solve(jacobian, taskRate, result);
  return result;
}

}  // namespace redlab
