#include "redlab/methods/solvers/pseudo_inverse.h"

#include "methods/solvers/solver_support.h"

namespace redlab {

namespace {

// Everything after the factorisation. The products run column by column: for the few columns
// of a planar task that is cheaper than Eigen's general matrix-vector kernels.
void solveWithSvd(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd, const Eigen::MatrixXd& jacobian,
                  const Eigen::VectorXd& taskRate, const PseudoInverseOptions& options,
                  PseudoInverseResult& result) {
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  result.singularValues = svd.singularValues();
  detail::setRankFromSingularValues(result, m, n, options.rankTolerance, &result.tolerance);
  const int rank = result.rank;

  // q-dot = sum_{i<=m'} v_i (u_i^T x-dot) / sigma_i  (Eq. 2.17 applied to x-dot).
  const Eigen::MatrixXd& u = svd.matrixU();
  const Eigen::MatrixXd& v = svd.matrixV();
  result.jointRates.setZero(n);
  for (int i = 0; i < rank; ++i)
    result.jointRates += v.col(i) * (u.col(i).dot(taskRate) / result.singularValues[i]);
  detail::computeTaskError(jacobian, taskRate, result);

  if (options.keepMatrices) {
    result.u = u;
    result.v = v;
    // J^+ = sum_i v_i u_i^T / sigma_i, entry by entry, so no outer-product temporary is made.
    result.pseudoInverse.setZero(n, m);
    for (int i = 0; i < rank; ++i) {
      const double sigma = result.singularValues[i];
      for (int col = 0; col < m; ++col)
        for (int row = 0; row < n; ++row)
          result.pseudoInverse(row, col) += v(row, i) * u(col, i) / sigma;
    }
  }
}

}  // namespace

PseudoInverseSolver::PseudoInverseSolver(PseudoInverseOptions options) : options_(options) {}

void PseudoInverseSolver::setOptions(const PseudoInverseOptions& options) {
  options_ = options;
}

void PseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                PseudoInverseResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  detail::beginSolve(result, true);
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;

  // Thin factors suffice for q-dot; the full ones are only needed to show u and v.
  const unsigned int factors = options_.keepMatrices ? (Eigen::ComputeFullU | Eigen::ComputeFullV)
                                                     : (Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd_.compute(jacobian, factors);
  solveWithSvd(svd_, jacobian, taskRate, options_, result);
}

PseudoInverseResult PseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian,
                                               const Eigen::VectorXd& taskRate) {
  PseudoInverseResult result;
  solve(jacobian, taskRate, result);
  return result;
}

}  // namespace redlab
