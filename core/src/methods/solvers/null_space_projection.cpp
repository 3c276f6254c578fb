#include "redlab/methods/solvers/null_space_projection.h"

#include <cmath>
#include <stdexcept>

#include "methods/solvers/solver_support.h"

namespace redlab {

NullSpaceProjectionSolver::NullSpaceProjectionSolver(NullSpaceProjectionOptions options) {
  setOptions(options);
}

void NullSpaceProjectionSolver::setOptions(const NullSpaceProjectionOptions& options) {
  if (!std::isfinite(options.lambda) || options.lambda < 0.0)
    throw std::invalid_argument("lambda must be a finite number >= 0");
  options_ = options;
}

void NullSpaceProjectionSolver::applyInverse(const Eigen::MatrixXd& jacobian,
                                             const Eigen::VectorXd& y, Eigen::VectorXd& out) {
  if (options_.lambda > 0.0) {
    scratchM_ = llt_.solve(y);
    out.noalias() = jacobian.transpose() * scratchM_;
    return;
  }
  const int rank = static_cast<int>((svd_.singularValues().array() > tolerance_).count());
  scratchM_.resize(rank);
  scratchM_.noalias() = svd_.matrixU().leftCols(rank).transpose() * y;
  scratchM_.array() /= svd_.singularValues().head(rank).array();
  out.noalias() = svd_.matrixV().leftCols(rank) * scratchM_;
}

void NullSpaceProjectionSolver::solve(const Eigen::MatrixXd& jacobian,
                                      const Eigen::VectorXd& taskRate,
                                      const Eigen::VectorXd& secondary,
                                      NullSpaceProjectionResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  if (secondary.size() != n)
    throw std::invalid_argument("the secondary vector v has " + std::to_string(secondary.size()) +
                                " entries, the arm has " + std::to_string(n) + " joints");
  detail::beginSolve(result, true);
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  if (!secondary.allFinite()) {
    detail::markFailed(result, SolveStatus::InvalidInput, "the secondary vector v is not finite", n,
                       m);
    return;
  }

  // The SVD gives the exact inverse and, in both modes, the singular values for diagnostics.
  svd_.compute(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  result.singularValues = svd_.singularValues();
  detail::setRankFromSingularValues(result, m, n, options_.rankTolerance, &tolerance_);
  if (options_.lambda > 0.0) {
    gram_.resize(m, m);
    gram_.noalias() = jacobian * jacobian.transpose();
    gram_.diagonal().array() += options_.lambda * options_.lambda;
    llt_.compute(gram_);
  }

  result.particularRate.resize(n);
  applyInverse(jacobian, taskRate, result.particularRate);
  // (I - J^+ J) v = v - J^+ (J v): two thin products instead of an n x n projector.
  jv_.resize(m);
  jv_.noalias() = jacobian * secondary;
  scratchN_.resize(n);
  applyInverse(jacobian, jv_, scratchN_);
  result.homogeneousRate = secondary - scratchN_;
  result.jointRates = result.particularRate + result.homogeneousRate;
  detail::computeTaskError(jacobian, taskRate, result);

  if (options_.keepMatrices) {
    result.pseudoInverse.resize(n, m);
    Eigen::VectorXd column(n);
    for (int i = 0; i < m; ++i) {
      applyInverse(jacobian, Eigen::VectorXd::Unit(m, i), column);
      result.pseudoInverse.col(i) = column;
    }
    result.projector = Eigen::MatrixXd::Identity(n, n) - result.pseudoInverse * jacobian;
  }
}

NullSpaceProjectionResult NullSpaceProjectionSolver::solve(const Eigen::MatrixXd& jacobian,
                                                           const Eigen::VectorXd& taskRate,
                                                           const Eigen::VectorXd& secondary) {
  NullSpaceProjectionResult result;
  solve(jacobian, taskRate, secondary, result);
  return result;
}

}  // namespace redlab
