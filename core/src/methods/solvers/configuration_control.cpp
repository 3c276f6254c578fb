#include "redlab/methods/solvers/configuration_control.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "methods/solvers/small_systems.h"
#include "methods/solvers/solver_support.h"

namespace redlab {

namespace {

void checkWeights(const Eigen::VectorXd& weights, const char* name, bool strictlyPositive) {
  for (int i = 0; i < weights.size(); ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < 0.0 || (strictlyPositive && w == 0.0))
      throw std::invalid_argument(
          std::string(name) + " entry " + std::to_string(i + 1) +
          (strictlyPositive ? " must be a finite number > 0" : " must be a finite number >= 0"));
  }
}

// The joint-space matrix counts as singular below this reciprocal condition number.
constexpr double kConditionLimit = 1e-12;
// Margin between the guaranteed bound on the condition number and the limit above, which
// covers the rounding of the bound and of Eigen's estimate.
constexpr double kConditionBoundMargin = 10.0;
constexpr const char* kSingularNormalMatrix =
    "J_e^T W_e J_e + J_c^T W_c J_c + W_v is singular; give W_v positive entries to damp it";

}  // namespace

ConfigurationControlSolver::ConfigurationControlSolver(ConfigurationControlOptions options) {
  setOptions(options);
}

void ConfigurationControlSolver::setOptions(const ConfigurationControlOptions& options) {
  checkWeights(options.mainWeights, "W_e", true);
  checkWeights(options.dampingWeights, "W_v", false);
  options_ = options;
  // Derived once here instead of on every solve.
  sqrtMainWeights_ = options.mainWeights.cwiseSqrt();
  const bool defaultDamping = options.dampingWeights.size() == 0;
  minDamping_ = defaultDamping ? kDefaultDampingWeight : options.dampingWeights.minCoeff();
  maxDamping_ = defaultDamping ? kDefaultDampingWeight : options.dampingWeights.maxCoeff();
}

void ConfigurationControlSolver::solve(const Eigen::MatrixXd& jacobian,
                                       const Eigen::VectorXd& taskRate, const TaskBlock& extra,
                                       ConfigurationControlResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  checkTaskBlock(extra, n);
  if (options_.mainWeights.size() != 0 && options_.mainWeights.size() != m)
    throw std::invalid_argument("W_e has " + std::to_string(options_.mainWeights.size()) +
                                " entries, the main task has " + std::to_string(m));
  if (options_.dampingWeights.size() != 0 && options_.dampingWeights.size() != n)
    throw std::invalid_argument("W_v has " + std::to_string(options_.dampingWeights.size()) +
                                " entries, the arm has " + std::to_string(n) + " joints");
  detail::beginSolve(result, options_.computeSingularValues);
  result.activeTaskRows = extra.activeRows();
  result.usedTaskSpaceForm = false;
  if (detail::rejectNonFinite(jacobian, taskRate, result) || !extra.desiredRate.allFinite()) {
    detail::markFailed(result, SolveStatus::InvalidInput, "an input is not finite", n, m);
    result.extraError.setZero(extra.rows());
    return;
  }
  if (options_.computeSingularValues)
    detail::computeSingularValues(probe_, jacobian, result);

  // Rows of [J_e; J_c] scaled by sqrt(weight), inactive rows dropped: then
  // J_e^T W_e J_e + J_c^T W_c J_c = S^T S and J_e^T W_e x-dot + J_c^T W_c z-dot = S^T y~.
  const int rows = m + result.activeTaskRows;
  stacked_.resize(rows, n);
  stackedRate_.resize(rows);
  if (sqrtMainWeights_.size() == 0) {
    stacked_.topRows(m) = jacobian;
    stackedRate_.head(m) = taskRate;
  } else {
    stacked_.topRows(m) = sqrtMainWeights_.asDiagonal() * jacobian;
    stackedRate_.head(m) = sqrtMainWeights_.cwiseProduct(taskRate);
  }
  int row = m;
  extra.forEachRow([&](int i) {
    if (!(extra.weights[i] > 0.0))
      return;
    const double w = std::sqrt(extra.weights[i]);
    stacked_.row(row) = w * extra.jacobian.row(i);
    stackedRate_[row] = w * extra.desiredRate[i];
    ++row;
  });

  const bool positiveDamping = minDamping_ > 0.0;
  using Form = ConfigurationControlOptions::Form;
  bool useTaskSpace =
      options_.form == Form::TaskSpace || (options_.form == Form::Automatic && rows < n);
  if (useTaskSpace && !positiveDamping)
    useTaskSpace = false;
  const bool solved = useTaskSpace ? solveTaskSpace(result) : solveJointSpace(result, n);
  if (!solved) {
    detail::markFailed(result, SolveStatus::SingularMatrix, kSingularNormalMatrix, n, m);
    result.extraError.setZero(extra.rows());
    return;
  }
  result.usedTaskSpaceForm = useTaskSpace;
  detail::computeTaskError(jacobian, taskRate, result);
  detail::computeExtraError(extra, result.jointRates, result.extraError);

  if (options_.keepMatrices) {
    result.normalMatrix.resize(n, n);
    result.normalMatrix.noalias() = stacked_.transpose() * stacked_;
    for (int j = 0; j < n; ++j)
      result.normalMatrix(j, j) += damping(j);
    result.normalInverse = result.normalMatrix.inverse();
  }
}

double ConfigurationControlSolver::damping(int joint) const {
  return options_.dampingWeights.size() ? options_.dampingWeights[joint] : kDefaultDampingWeight;
}

bool ConfigurationControlSolver::conditionCheckNeeded(int n) const {
  // With every W_v entry > 0, S^T S + W_v is positive definite with
  // cond_2 <= (||S||_F^2 + max W_v) / min W_v, and cond_1 <= n cond_2. When that bound is far
  // below 1 / kConditionLimit, the rcond() test cannot fail and is skipped.
  if (!(minDamping_ > 0.0))
    return true;
  const double conditionBound = n * (stacked_.squaredNorm() + maxDamping_) / minDamping_;
  return !(conditionBound * kConditionBoundMargin < 1.0 / kConditionLimit);
}

namespace {

// The joint-space system for n <= 4 joints in fixed-size types, unrolled.
template <int N, typename Damping>
bool solveSmallJointSpace(const Eigen::MatrixXd& stacked, const Eigen::VectorXd& stackedRate,
                          Damping&& damping, bool checkCondition,
                          Eigen::MatrixXd& conditionWorkspace, Eigen::VectorXd& jointRates) {
  Eigen::Matrix<double, N, N> normal;
  Eigen::Matrix<double, N, 1> rhs;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= i; ++j)
      normal(i, j) = normal(j, i) = stacked.col(i).dot(stacked.col(j));
    normal(i, i) += damping(i);
    rhs[i] = stacked.col(i).dot(stackedRate);
  }
  detail::SmallCholesky<N> cholesky;
  if (!cholesky.compute(normal))
    return false;
  if (checkCondition &&
      detail::reciprocalCondition(conditionWorkspace, normal, cholesky) < kConditionLimit)
    return false;
  jointRates = cholesky.solve(rhs);
  return true;
}

// The task-space system for at most 4 stacked rows in fixed-size types, unrolled.
template <int R, typename Damping>
bool solveSmallTaskSpace(const Eigen::MatrixXd& stacked, const Eigen::VectorXd& stackedRate,
                         Damping&& damping, Eigen::VectorXd& jointRates) {
  const detail::FixedRowsMap<R> rows(stacked.data(), R, stacked.cols());
  Eigen::Matrix<double, R, R> gram = Eigen::Matrix<double, R, R>::Identity();
  for (Eigen::Index k = 0; k < rows.cols(); ++k)
    gram.noalias() += (rows.col(k) / damping(static_cast<int>(k))) * rows.col(k).transpose();
  detail::SmallCholesky<R> cholesky;
  if (!cholesky.compute(gram))
    return false;
  const Eigen::Matrix<double, R, 1> multiplier = cholesky.solve(stackedRate);
  jointRates.resize(rows.cols());
  for (Eigen::Index k = 0; k < rows.cols(); ++k)
    jointRates[k] = (rows.col(k) / damping(static_cast<int>(k))).dot(multiplier);
  return true;
}

}  // namespace

bool ConfigurationControlSolver::solveJointSpace(ConfigurationControlResult& result, int n) {
  const bool checkCondition = conditionCheckNeeded(n);
  const auto damping = [this](int joint) { return this->damping(joint); };
  switch (n) {
    case 2:
      return solveSmallJointSpace<2>(stacked_, stackedRate_, damping, checkCondition,
                                     conditionWorkspace_, result.jointRates);
    case 3:
      return solveSmallJointSpace<3>(stacked_, stackedRate_, damping, checkCondition,
                                     conditionWorkspace_, result.jointRates);
    case 4:
      return solveSmallJointSpace<4>(stacked_, stackedRate_, damping, checkCondition,
                                     conditionWorkspace_, result.jointRates);
    default:
      break;
  }
  normal_.resize(n, n);
  normal_.noalias() = stacked_.transpose() * stacked_;
  for (int j = 0; j < n; ++j)
    normal_(j, j) += damping(j);
  rhs_.resize(n);
  rhs_.noalias() = stacked_.transpose() * stackedRate_;
  const double normalNorm = checkCondition ? detail::lowerSymmetricL1Norm(normal_) : 0.0;
  llt_.compute(normal_);
  if (llt_.info() != Eigen::Success)
    return false;
  if (checkCondition) {
    const auto solve = [this](const auto& b, auto& x) {
      x = b;
      llt_.solveInPlace(x);
    };
    if (detail::reciprocalCondition(conditionWorkspace_, normalNorm, n, solve, solve) <
        kConditionLimit)
      return false;
  }
  result.jointRates = llt_.solve(rhs_);
  return true;
}

bool ConfigurationControlSolver::solveTaskSpace(ConfigurationControlResult& result) {
  // (S^T S + D)^-1 S^T y = D^-1 S^T (S D^-1 S^T + I)^-1 y  (Woodbury), D = W_v > 0.
  const int rows = static_cast<int>(stacked_.rows());
  const int n = static_cast<int>(stacked_.cols());
  const auto damping = [this](int joint) { return this->damping(joint); };
  switch (rows) {
    case 1:
      return solveSmallTaskSpace<1>(stacked_, stackedRate_, damping, result.jointRates);
    case 2:
      return solveSmallTaskSpace<2>(stacked_, stackedRate_, damping, result.jointRates);
    case 3:
      return solveSmallTaskSpace<3>(stacked_, stackedRate_, damping, result.jointRates);
    case 4:
      return solveSmallTaskSpace<4>(stacked_, stackedRate_, damping, result.jointRates);
    default:
      break;
  }
  scaled_.resize(rows, n);
  for (int j = 0; j < n; ++j)
    scaled_.col(j) = stacked_.col(j) / damping(j);
  taskGram_.resize(rows, rows);
  taskGram_.noalias() = scaled_ * stacked_.transpose();
  taskGram_.diagonal().array() += 1.0;
  llt_.compute(taskGram_);
  if (llt_.info() != Eigen::Success)
    return false;
  multiplier_ = llt_.solve(stackedRate_);
  result.jointRates.resize(n);
  result.jointRates.noalias() = scaled_.transpose() * multiplier_;
  return true;
}

ConfigurationControlResult ConfigurationControlSolver::solve(const Eigen::MatrixXd& jacobian,
                                                             const Eigen::VectorXd& taskRate,
                                                             const TaskBlock& extra) {
  ConfigurationControlResult result;
  solve(jacobian, taskRate, extra, result);
  return result;
}

}  // namespace redlab
