#include "redlab/methods/solvers/damped_least_squares.h"

#include <cmath>
#include <stdexcept>

#include "methods/solvers/small_systems.h"
#include "methods/solvers/solver_support.h"

namespace redlab {

namespace {

// Below this reciprocal condition number J J^T counts as singular when lambda = 0.
constexpr double kUndampedConditionLimit = 1e-12;
constexpr const char* kSingularDampedMatrix =
    "J J^T + lambda^2 I is singular: lambda = 0 at a singular posture";

// q-dot = J^T multiplier and, with keepMatrices, J^T (J J^T + l^2 I)^-1 for a J of M rows.
template <int M>
void finishSmall(const Eigen::MatrixXd& jacobian, const Eigen::Matrix<double, M, 1>& multiplier,
                 const Eigen::Matrix<double, M, M>* gramInverse, DampedLeastSquaresResult& result) {
  const detail::FixedRowsMap<M> rows(jacobian.data(), M, jacobian.cols());
  result.jointRates.resize(jacobian.cols());
  result.jointRates.noalias() = rows.transpose() * multiplier;
  if (gramInverse) {
    result.dampedInverse.resize(jacobian.cols(), M);
    result.dampedInverse.noalias() = rows.transpose() * *gramInverse;
  }
}

// The m x m system for m = 2 or 3 (every planar task) in fixed-size types, unrolled; only the
// n-long products remain dynamic. False when the matrix is singular.
template <int M>
bool solveSmall(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate, double lambda,
                bool keepMatrices, Eigen::MatrixXd& conditionWorkspace,
                DampedLeastSquaresResult& result) {
  using Square = Eigen::Matrix<double, M, M>;
  const Square gram = detail::shiftedRowGram<M>(jacobian, lambda * lambda);
  Square gramInverse;
  detail::SmallCholesky<M> cholesky;
  if (!cholesky.compute(gram))
    return false;
  if (lambda == 0.0 &&
      detail::reciprocalCondition(conditionWorkspace, gram, cholesky) < kUndampedConditionLimit)
    return false;
  if (keepMatrices)
    gramInverse = cholesky.inverse();
  finishSmall<M>(jacobian, cholesky.solve(taskRate), keepMatrices ? &gramInverse : nullptr, result);
  return true;
}

// The planar position task (n >= 2) with lambda > 0, which every step of a run of the book's
// examples solves, in one pass with J viewed as 2 x N (N = 3, the book's arms, unrolls completely;
// other joint counts take Eigen::Dynamic with the same code): J J^T, the singular values when
// asked, the 2 x 2 inverse, q-dot and the task error. As separate dynamic-size calls these
// cost twice the arithmetic.
enum class TwoRowOutcome {
  Solved,
  Singular,  // only through overflow: the matrix is positive definite for lambda > 0
  // J or x-dot may hold NaN or infinity (or squares overflowed): the caller looks closer.
  MaybeNotFinite,
};

template <int N>
TwoRowOutcome solveTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                           const DampedLeastSquaresOptions& options,
                           DampedLeastSquaresResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  detail::twoRowGram(rows, a, b, c);
  // A NaN or an infinity anywhere in J reaches a or c, so two tests replace a scan of every
  // entry before the solve.
  if (!std::isfinite(a + c) || !std::isfinite(taskRate[0] + taskRate[1]))
    return TwoRowOutcome::MaybeNotFinite;
  if (options.computeSingularValues) {
    result.singularValues.resize(2);
    double& largest = result.singularValues[0];
    double& smallest = result.singularValues[1];
    detail::twoRowSingularValues(rows, a, b, c, largest, smallest);
    result.rank = detail::twoRowRank(largest, smallest, n);
    result.metSingularity = result.rank < 2;
  }
  const double shift = options.lambda * options.lambda;
  Eigen::Matrix2d gram;
  gram << a + shift, b, b, c + shift;
  Eigen::Matrix2d gramInverse;
  if (!detail::invertSpd2x2(gram, gramInverse))
    return TwoRowOutcome::Singular;
  const Eigen::Vector2d rate(taskRate[0], taskRate[1]);
  const Eigen::Vector2d multiplier = gramInverse * rate;
  result.jointRates.resize(n);
  Eigen::Map<Eigen::Matrix<double, N, 1>> jointRates(result.jointRates.data(), n);
  jointRates.noalias() = rows.transpose() * multiplier;
  result.taskError.resize(2);
  Eigen::Map<Eigen::Vector2d>(result.taskError.data()) = rows * jointRates - rate;
  if (options.keepMatrices) {
    result.dampedInverse.resize(n, 2);
    result.dampedInverse.noalias() = rows.transpose() * gramInverse;
  }
  return TwoRowOutcome::Solved;
}

}  // namespace

DampedLeastSquaresSolver::DampedLeastSquaresSolver(DampedLeastSquaresOptions options) {
  setOptions(options);
}

void DampedLeastSquaresSolver::setOptions(const DampedLeastSquaresOptions& options) {
  if (!std::isfinite(options.lambda) || options.lambda < 0.0)
    throw std::invalid_argument("lambda must be a finite number >= 0");
  options_ = options;
}

bool DampedLeastSquaresSolver::solveGeneral(const Eigen::MatrixXd& jacobian,
                                            const Eigen::VectorXd& taskRate,
                                            DampedLeastSquaresResult& result) {
  const Eigen::Index m = jacobian.rows();
  const double lambda = options_.lambda;
  gram_.resize(m, m);
  gram_.noalias() = jacobian * jacobian.transpose();
  gram_.diagonal().array() += lambda * lambda;
  const double gramNorm = detail::lowerSymmetricL1Norm(gram_);
  llt_.compute(gram_);
  if (llt_.info() != Eigen::Success)
    return false;
  if (lambda == 0.0) {
    const auto solve = [this](const auto& b, auto& x) {
      x = b;
      llt_.solveInPlace(x);
    };
    if (detail::reciprocalCondition(conditionWorkspace_, gramNorm, m, solve, solve) <
        kUndampedConditionLimit)
      return false;
  }
  multiplier_ = llt_.solve(taskRate);
  result.jointRates.resize(jacobian.cols());
  result.jointRates.noalias() = jacobian.transpose() * multiplier_;
  if (options_.keepMatrices) {
    gramInverse_.setIdentity(m, m);
    llt_.solveInPlace(gramInverse_);
    result.dampedInverse.resize(jacobian.cols(), m);
    result.dampedInverse.noalias() = jacobian.transpose() * gramInverse_;
  }
  return true;
}

void DampedLeastSquaresSolver::solve(const Eigen::MatrixXd& jacobian,
                                     const Eigen::VectorXd& taskRate,
                                     DampedLeastSquaresResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  detail::beginSolve(result, options_.computeSingularValues);
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  if (m == 2 && n >= 2 && options_.lambda > 0.0) {
    const TwoRowOutcome outcome =
        n == 3 ? solveTwoRows<3>(jacobian, taskRate, options_, result)
               : solveTwoRows<Eigen::Dynamic>(jacobian, taskRate, options_, result);
    if (outcome == TwoRowOutcome::Singular) {
      detail::markFailed(result, SolveStatus::SingularMatrix, kSingularDampedMatrix, n, m);
      result.metSingularity = true;
    }
    // Finite entries whose squares overflowed take the general path below.
    if (outcome != TwoRowOutcome::MaybeNotFinite)
      return;
  }
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  if (options_.computeSingularValues)
    detail::computeSingularValues(probe_, jacobian, result);

  // (J^T J + l^2 I)^-1 J^T = J^T (J J^T + l^2 I)^-1: factor the m x m side.
  const double lambda = options_.lambda;
  const bool keep = options_.keepMatrices;
  bool solved = false;
  switch (m) {
    case 2:
      solved = solveSmall<2>(jacobian, taskRate, lambda, keep, conditionWorkspace_, result);
      break;
    case 3:
      solved = solveSmall<3>(jacobian, taskRate, lambda, keep, conditionWorkspace_, result);
      break;
    default:
      solved = solveGeneral(jacobian, taskRate, result);
  }
  if (!solved) {
    detail::markFailed(result, SolveStatus::SingularMatrix, kSingularDampedMatrix, n, m);
    result.metSingularity = true;
    return;
  }
  detail::computeTaskError(jacobian, taskRate, result);
}

DampedLeastSquaresResult DampedLeastSquaresSolver::solve(const Eigen::MatrixXd& jacobian,
                                                         const Eigen::VectorXd& taskRate) {
  DampedLeastSquaresResult result;
  solve(jacobian, taskRate, result);
  return result;
}

}  // namespace redlab
