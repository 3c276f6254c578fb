#include "redlab/solvers/augmented_jacobian.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/SVD>

#include "redlab/jacobian_analysis.h"
#include "solvers/solver_support.h"

namespace redlab {

AugmentedJacobianSolver::AugmentedJacobianSolver(AugmentedJacobianOptions options)
    : options_(options) {}

void AugmentedJacobianSolver::solve(const Eigen::MatrixXd& jacobian,
                                    const Eigen::VectorXd& taskRate, const TaskBlock& extra,
                                    AugmentedJacobianResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  checkTaskBlock(extra, n);
  detail::beginSolve(result, options_.computeSingularValues);
  result.determinant = 0.0;
  result.reciprocalCondition = 0.0;
  const int r = extra.rows();
  if (m + r != n) {
    std::ostringstream message;
    message << "the augmented Jacobian needs exactly r = n - m = " << (n - m)
            << " additional task rows, got " << r;
    detail::markFailed(result, SolveStatus::InvalidInput, message.str(), n, m);
    result.extraError.setZero(r);
    return;
  }
  if (detail::rejectNonFinite(jacobian, taskRate, result) ||
      !extra.desiredRate.allFinite()) {
    detail::markFailed(result, SolveStatus::InvalidInput, "an input is not finite", n, m);
    result.extraError.setZero(r);
    return;
  }
  if (options_.computeSingularValues) detail::computeSingularValues(probe_, jacobian, result);

  augmented_.resize(n, n);
  augmented_.topRows(m) = jacobian;
  augmented_.bottomRows(r) = extra.jacobian;
  rate_.resize(n);
  rate_.head(m) = taskRate;
  rate_.tail(r) = extra.desiredRate;
  lu_.compute(augmented_);
  result.determinant = lu_.determinant();
  result.reciprocalCondition = lu_.rcond();
  if (!std::isfinite(result.determinant)) result.determinant = 0.0;
  if (!std::isfinite(result.reciprocalCondition)) result.reciprocalCondition = 0.0;
  if (options_.keepMatrices) result.augmentedJacobian = augmented_;

  if (!(result.reciprocalCondition >= options_.reciprocalConditionLimit)) {
    // Tell the two causes apart: J_e itself rank-deficient, or a conflict with J_c.
    const JacobianAnalysis main = analyzeJacobian(jacobian);
    const bool kinematic = main.rank < m;
    std::ostringstream message;
    message << "J_a is singular (det = " << result.determinant << "): "
            << (kinematic ? "J_e has lost rank, a kinematic singularity"
                          : "the additional task conflicts with the main task, an algorithmic "
                            "singularity (Sec. 2.2.1.2)");
    detail::markFailed(result,
                       kinematic ? SolveStatus::KinematicSingularity
                                 : SolveStatus::AlgorithmicSingularity,
                       message.str(), n, m);
    result.metSingularity = kinematic;
    result.extraError.setZero(r);
    return;
  }
  result.jointRates = lu_.solve(rate_);
  detail::computeTaskError(jacobian, taskRate, result);
  result.extraError.resize(r);
  result.extraError.noalias() = extra.jacobian * result.jointRates;
  result.extraError -= extra.desiredRate;
  if (options_.keepMatrices) result.inverse = lu_.inverse();
}

AugmentedJacobianResult AugmentedJacobianSolver::solve(const Eigen::MatrixXd& jacobian,
                                                       const Eigen::VectorXd& taskRate,
                                                       const TaskBlock& extra) {
  AugmentedJacobianResult result;
  solve(jacobian, taskRate, extra, result);
  return result;
}

}  // namespace redlab
