#include "redlab/methods/solvers/augmented_jacobian.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/SVD>

#include "methods/solvers/condition_estimate.h"
#include "methods/solvers/solver_support.h"
#include "redlab/kinematics/jacobian_analysis.h"

namespace redlab {

AugmentedJacobianSolver::AugmentedJacobianSolver(AugmentedJacobianOptions options)
    : options_(options) {}

// Messages are formatted into a stack buffer and copied into the result's reserved storage,
// so a warmed-up solver reports a singularity without touching the heap.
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
  char message[detail::kMessageCapacity];
  if (m + r != n) {
    std::snprintf(message, sizeof message,
                  "the augmented Jacobian needs exactly r = n - m = %d additional task rows, "
                  "got %d",
                  n - m, r);
    detail::markFailed(result, SolveStatus::InvalidInput, message, n, m);
    result.extraError.setZero(r);
    return;
  }
  if (detail::rejectNonFinite(jacobian, taskRate, result) || !extra.desiredRate.allFinite()) {
    detail::markFailed(result, SolveStatus::InvalidInput, "an input is not finite", n, m);
    result.extraError.setZero(r);
    return;
  }
  if (options_.computeSingularValues)
    detail::computeSingularValues(probe_, jacobian, result);

  augmented_.resize(n, n);
  augmented_.topRows(m) = jacobian;
  if (r > 0)
    augmented_.bottomRows(r) = extra.jacobian;  // an empty block may be 0 x 0
  rate_.resize(n);
  rate_.head(m) = taskRate;
  rate_.tail(r) = extra.desiredRate;
  const double augmentedNorm = detail::l1Norm(augmented_);
  lu_.compute(augmented_);
  result.determinant = lu_.determinant();
  // An exactly zero pivot makes J_a singular whatever the estimate says: Eigen's triangular
  // solves skip 0/0, so the estimate can come out finite while the solve would divide by 0.
  const bool zeroPivot = (lu_.matrixLU().diagonal().array() == 0.0).any();
  result.reciprocalCondition = zeroPivot ? 0.0 : reciprocalCondition(augmentedNorm);
  if (!std::isfinite(result.determinant))
    result.determinant = 0.0;
  if (!std::isfinite(result.reciprocalCondition))
    result.reciprocalCondition = 0.0;
  if (options_.keepMatrices)
    result.augmentedJacobian = augmented_;

  if (!(result.reciprocalCondition >= options_.reciprocalConditionLimit)) {
    // Tell the two causes apart: J_e itself rank-deficient, or a conflict with J_c.
    const bool kinematic = mainTaskRank(jacobian, result) < m;
    std::snprintf(message, sizeof message, "J_a is singular (det = %g): %s", result.determinant,
                  kinematic ? "J_e has lost rank, a kinematic singularity"
                            : "the additional task conflicts with the main task, an algorithmic "
                              "singularity (Sec. 2.2.1.2)");
    detail::markFailed(
        result, kinematic ? SolveStatus::KinematicSingularity : SolveStatus::AlgorithmicSingularity,
        message, n, m);
    result.metSingularity = kinematic;
    result.extraError.setZero(r);
    return;
  }
  result.jointRates = lu_.solve(rate_);
  detail::computeTaskError(jacobian, taskRate, result);
  detail::computeExtraError(extra, result.jointRates, result.extraError);
  if (options_.keepMatrices)
    result.inverse = lu_.inverse();
}

double AugmentedJacobianSolver::reciprocalCondition(double augmentedNorm) {
  const auto solve = [this](const auto& b, auto& x) { x = lu_.solve(b); };
  // P J_a = L U, so J_a^T x = b is U^T w = b, then L^T v = w, then x = P^T v. The permutation
  // is applied out of place: in place, Eigen would allocate a scratch mask.
  const auto solveTransposed = [this](const auto& b, auto& x) {
    transposedScratch_ = b;
    lu_.matrixLU().template triangularView<Eigen::Upper>().transpose().solveInPlace(
        transposedScratch_);
    lu_.matrixLU().template triangularView<Eigen::UnitLower>().transpose().solveInPlace(
        transposedScratch_);
    x.noalias() = lu_.permutationP().transpose() * transposedScratch_;
  };
  return detail::reciprocalCondition(conditionWorkspace_, augmentedNorm, augmented_.rows(), solve,
                                     solveTransposed);
}

int AugmentedJacobianSolver::mainTaskRank(const Eigen::MatrixXd& jacobian,
                                          const AugmentedJacobianResult& result) {
  // With computeSingularValues the probe already holds J_e's singular values.
  if (options_.computeSingularValues)
    return result.rank;
  probe_.compute(jacobian, 0);
  const Eigen::VectorXd& sigma = probe_.singularValues();
  const double tolerance = defaultRankTolerance(sigma, static_cast<int>(jacobian.rows()),
                                                static_cast<int>(jacobian.cols()));
  return static_cast<int>((sigma.array() > tolerance).count());
}

AugmentedJacobianResult AugmentedJacobianSolver::solve(const Eigen::MatrixXd& jacobian,
                                                       const Eigen::VectorXd& taskRate,
                                                       const TaskBlock& extra) {
  AugmentedJacobianResult result;
  solve(jacobian, taskRate, extra, result);
  return result;
}

}  // namespace redlab
