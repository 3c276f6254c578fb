#include "redlab/solvers/configuration_control.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "solvers/solver_support.h"

namespace redlab {

namespace {

void checkWeights(const Eigen::VectorXd& weights, const char* name, bool strictlyPositive) {
  for (int i = 0; i < weights.size(); ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < 0.0 || (strictlyPositive && w == 0.0))
      throw std::invalid_argument(std::string(name) + " entry " + std::to_string(i + 1) +
                                  (strictlyPositive ? " must be a finite number > 0"
                                                    : " must be a finite number >= 0"));
  }
}

constexpr double kDefaultDamping = 0.1;

}  // namespace

ConfigurationControlSolver::ConfigurationControlSolver(ConfigurationControlOptions options) {
  setOptions(options);
}

void ConfigurationControlSolver::setOptions(const ConfigurationControlOptions& options) {
  checkWeights(options.mainWeights, "W_e", true);
  checkWeights(options.dampingWeights, "W_v", false);
  options_ = options;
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
  if (options_.computeSingularValues) detail::computeSingularValues(probe_, jacobian, result);

  // Rows of [J_e; J_c] scaled by sqrt(weight), inactive rows dropped: then
  // J_e^T W_e J_e + J_c^T W_c J_c = S^T S and J_e^T W_e x-dot + J_c^T W_c z-dot = S^T y~.
  const int rows = m + result.activeTaskRows;
  stacked_.resize(rows, n);
  stackedRate_.resize(rows);
  for (int i = 0; i < m; ++i) {
    const double w = options_.mainWeights.size() ? std::sqrt(options_.mainWeights[i]) : 1.0;
    stacked_.row(i) = w * jacobian.row(i);
    stackedRate_[i] = w * taskRate[i];
  }
  int row = m;
  for (int i = 0; i < extra.rows(); ++i) {
    if (!(extra.weights[i] > 0.0)) continue;
    const double w = std::sqrt(extra.weights[i]);
    stacked_.row(row) = w * extra.jacobian.row(i);
    stackedRate_[row] = w * extra.desiredRate[i];
    ++row;
  }

  const bool positiveDamping =
      options_.dampingWeights.size() == 0 || (options_.dampingWeights.array() > 0.0).all();
  using Form = ConfigurationControlOptions::Form;
  bool useTaskSpace = options_.form == Form::TaskSpace ||
                      (options_.form == Form::Automatic && rows < n);
  if (useTaskSpace && !positiveDamping) useTaskSpace = false;
  const bool solved = useTaskSpace ? solveTaskSpace(result) : solveJointSpace(result, n);
  if (!solved) {
    detail::markFailed(result, SolveStatus::SingularMatrix,
                       "J_e^T W_e J_e + J_c^T W_c J_c + W_v is singular; give W_v positive "
                       "entries to damp it",
                       n, m);
    result.extraError.setZero(extra.rows());
    return;
  }
  result.usedTaskSpaceForm = useTaskSpace;
  detail::computeTaskError(jacobian, taskRate, result);
  result.extraError.resize(extra.rows());
  result.extraError.noalias() = extra.jacobian * result.jointRates;
  result.extraError -= extra.desiredRate;

  if (options_.keepMatrices) {
    result.normalMatrix = stacked_.transpose() * stacked_;
    for (int j = 0; j < n; ++j) result.normalMatrix(j, j) += damping(j);
    result.normalInverse = result.normalMatrix.inverse();
  }
}

double ConfigurationControlSolver::damping(int joint) const {
  return options_.dampingWeights.size() ? options_.dampingWeights[joint] : kDefaultDamping;
}

bool ConfigurationControlSolver::solveJointSpace(ConfigurationControlResult& result, int n) {
  normal_.resize(n, n);
  normal_.noalias() = stacked_.transpose() * stacked_;
  for (int j = 0; j < n; ++j) normal_(j, j) += damping(j);
  rhs_.resize(n);
  rhs_.noalias() = stacked_.transpose() * stackedRate_;
  llt_.compute(normal_);
  if (llt_.info() != Eigen::Success || llt_.rcond() < 1e-12) return false;
  result.jointRates = llt_.solve(rhs_);
  return true;
}

bool ConfigurationControlSolver::solveTaskSpace(ConfigurationControlResult& result) {
  // (S^T S + D)^-1 S^T y = D^-1 S^T (S D^-1 S^T + I)^-1 y  (Woodbury), D = W_v > 0.
  const int rows = static_cast<int>(stacked_.rows());
  const int n = static_cast<int>(stacked_.cols());
  scaled_.resize(rows, n);
  for (int j = 0; j < n; ++j) scaled_.col(j) = stacked_.col(j) / damping(j);
  taskGram_.resize(rows, rows);
  taskGram_.noalias() = scaled_ * stacked_.transpose();
  taskGram_.diagonal().array() += 1.0;
  llt_.compute(taskGram_);
  if (llt_.info() != Eigen::Success) return false;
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
