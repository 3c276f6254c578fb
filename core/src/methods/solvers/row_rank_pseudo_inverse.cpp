#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"

#include "methods/solvers/small_systems.h"
#include "methods/solvers/solver_support.h"

namespace redlab {

namespace {

constexpr const char* kSingularRowMatrix =
    "J J^T is singular (J_e has lost row rank); Eq. 2.18 does not apply here, use the SVD "
    "pseudo-inverse or damped least squares";

// J J^T for m = 2 or 3 (every planar task) in fixed-size types, unrolled; only the n-long
// products remain dynamic. False when J J^T is singular.
template <int M>
bool solveSmall(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                const RowRankOptions& options, Eigen::MatrixXd& conditionWorkspace,
                RowRankResult& result) {
  const Eigen::Matrix<double, M, M> gram = detail::shiftedRowGram<M>(jacobian, 0.0);
  detail::SmallCholesky<M> cholesky;
  const bool factored = cholesky.compute(gram);
  result.reciprocalCondition =
      factored ? detail::reciprocalCondition(conditionWorkspace, gram, cholesky) : 0.0;
  if (!factored || result.reciprocalCondition < options.reciprocalConditionLimit)
    return false;
  const detail::FixedRowsMap<M> rows(jacobian.data(), M, jacobian.cols());
  const Eigen::Matrix<double, M, 1> multiplier = cholesky.solve(taskRate);
  result.jointRates.resize(jacobian.cols());
  result.jointRates.noalias() = rows.transpose() * multiplier;
  if (options.keepMatrices) {
    const Eigen::Matrix<double, M, M> gramInverse = cholesky.inverse();
    result.pseudoInverse.resize(jacobian.cols(), M);
    result.pseudoInverse.noalias() = rows.transpose() * gramInverse;
  }
  return true;
}

}  // namespace

RowRankPseudoInverseSolver::RowRankPseudoInverseSolver(RowRankOptions options)
    : options_(options) {}

bool RowRankPseudoInverseSolver::solveGeneral(const Eigen::MatrixXd& jacobian,
                                              const Eigen::VectorXd& taskRate,
                                              RowRankResult& result) {
  const Eigen::Index m = jacobian.rows();
  gram_.resize(m, m);
  gram_.noalias() = jacobian * jacobian.transpose();
  const double gramNorm = detail::lowerSymmetricL1Norm(gram_);
  llt_.compute(gram_);
  const bool factored = llt_.info() == Eigen::Success;
  const auto solve = [this](const auto& b, auto& x) {
    x = b;
    llt_.solveInPlace(x);
  };
  result.reciprocalCondition =
      factored ? detail::reciprocalCondition(conditionWorkspace_, gramNorm, m, solve, solve) : 0.0;
  if (!factored || result.reciprocalCondition < options_.reciprocalConditionLimit)
    return false;
  multiplier_ = llt_.solve(taskRate);
  result.jointRates.resize(jacobian.cols());
  result.jointRates.noalias() = jacobian.transpose() * multiplier_;
  if (options_.keepMatrices) {
    gramInverse_.setIdentity(m, m);
    llt_.solveInPlace(gramInverse_);
    result.pseudoInverse.resize(jacobian.cols(), m);
    result.pseudoInverse.noalias() = jacobian.transpose() * gramInverse_;
  }
  return true;
}

void RowRankPseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian,
                                       const Eigen::VectorXd& taskRate, RowRankResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  detail::beginSolve(result, options_.computeSingularValues);
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  if (options_.computeSingularValues)
    detail::computeSingularValues(probe_, jacobian, result);

  bool solved = false;
  switch (m) {
    case 2:
      solved = solveSmall<2>(jacobian, taskRate, options_, conditionWorkspace_, result);
      break;
    case 3:
      solved = solveSmall<3>(jacobian, taskRate, options_, conditionWorkspace_, result);
      break;
    default:
      solved = solveGeneral(jacobian, taskRate, result);
  }
  if (!solved) {
    detail::markFailed(result, SolveStatus::SingularMatrix, kSingularRowMatrix, n, m);
    result.metSingularity = true;
    return;
  }
  detail::computeTaskError(jacobian, taskRate, result);
}

RowRankResult RowRankPseudoInverseSolver::solve(const Eigen::MatrixXd& jacobian,
                                                const Eigen::VectorXd& taskRate) {
  RowRankResult result;
  solve(jacobian, taskRate, result);
  return result;
}

}  // namespace redlab
