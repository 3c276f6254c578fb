#include "methods/solvers/solver_support.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "finite_values.h"
#include "methods/solvers/small_systems.h"
#include "redlab/kinematics/jacobian_analysis.h"

namespace redlab {

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Ok:
      return "ok";
    case SolveStatus::SingularMatrix:
      return "singular matrix";
    case SolveStatus::AlgorithmicSingularity:
      return "algorithmic singularity";
    case SolveStatus::KinematicSingularity:
      return "kinematic singularity";
    case SolveStatus::InvalidInput:
      return "invalid input";
  }
  return "unknown";
}

namespace detail {

void throwMainTaskMismatch(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate) {
  if (jacobian.rows() == 0 || jacobian.cols() == 0)
    throw std::invalid_argument("the Jacobian is empty");
  throw std::invalid_argument("the task rate has " + std::to_string(taskRate.size()) +
                              " entries, the Jacobian has " + std::to_string(jacobian.rows()) +
                              " rows");
}

void markFailed(VelocitySolution& result, SolveStatus status, const char* message, int n, int m) {
  result.status = status;
  result.message.assign(message);
  result.jointRates.setZero(n);
  result.taskError.setZero(m);
}

bool rejectNonFinite(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                     VelocitySolution& result) {
  if (allFiniteValues(jacobian) && allFiniteValues(taskRate))
    return false;
  markFailed(result, SolveStatus::InvalidInput, "the Jacobian or task rate is not finite",
             static_cast<int>(jacobian.cols()), static_cast<int>(jacobian.rows()));
  return true;
}

namespace {

template <int M>
void computeSmallTaskError(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                           VelocitySolution& result) {
  const FixedRowsMap<M> rows(jacobian.data(), M, jacobian.cols());
  const Eigen::Matrix<double, M, 1> rate = rows * result.jointRates;
  result.taskError = rate - taskRate;
}

template <int K>
void computeSmallExtraError(const TaskBlock& extra, const Eigen::VectorXd& jointRates,
                            Eigen::VectorXd& extraError) {
  const FixedRowsMap<K> rows(extra.jacobian.data(), K, extra.jacobian.cols());
  const Eigen::Matrix<double, K, 1> rate = rows * jointRates;
  extraError = rate - extra.desiredRate;
}

}  // namespace

void computeExtraError(const TaskBlock& extra, const Eigen::VectorXd& jointRates,
                       Eigen::VectorXd& extraError) {
  switch (extra.rows()) {
    case 0:
      // An empty block may be 0 x 0 rather than 0 x n; no product is formed for it.
      extraError.resize(0);
      return;
    case 1:
      return computeSmallExtraError<1>(extra, jointRates, extraError);
    case 2:
      return computeSmallExtraError<2>(extra, jointRates, extraError);
    case 3:
      return computeSmallExtraError<3>(extra, jointRates, extraError);
    default:
      if (extra.listsRows) {
        // An unlisted row is zero, and so is its error: only the listed rows are formed.
        extraError.setZero(extra.rows());
        for (int row : extra.listedRows)
          extraError[row] = extra.jacobian.row(row).dot(jointRates) - extra.desiredRate[row];
        return;
      }
      extraError.resize(extra.rows());
      extraError.noalias() = extra.jacobian * jointRates;
      extraError -= extra.desiredRate;
  }
}

void computeTaskError(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                      VelocitySolution& result) {
  switch (jacobian.rows()) {
    case 2:
      return computeSmallTaskError<2>(jacobian, taskRate, result);
    case 3:
      return computeSmallTaskError<3>(jacobian, taskRate, result);
    default:
      result.taskError.resize(jacobian.rows());
      result.taskError.noalias() = jacobian * result.jointRates;
      result.taskError -= taskRate;
  }
}

void selectActiveRows(const TaskBlock& extra, int cols, Eigen::MatrixXd& jacobian,
                      Eigen::VectorXd& rate) {
  const int active = extra.rows() > 0 ? extra.activeRows() : 0;
  jacobian.resize(active, cols);
  rate.resize(active);
  int row = 0;
  extra.forEachRow([&](int i) {
    if (!(extra.weights[i] > 0.0))
      return;
    jacobian.row(row) = extra.jacobian.row(i);
    rate[row] = extra.desiredRate[i];
    ++row;
  });
}

bool beginPrioritySolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                        const TaskBlock& extra, VelocitySolution& result,
                        Eigen::MatrixXd& activeJacobian, Eigen::VectorXd& activeRate) {
  checkMainTask(jacobian, taskRate);
  const int n = static_cast<int>(jacobian.cols());
  if (extra.rows() > 0)
    checkTaskBlock(extra, n);
  beginSolve(result, true);
  if (rejectNonFinite(jacobian, taskRate, result))
    return false;
  selectActiveRows(extra, n, activeJacobian, activeRate);
  if (allFiniteValues(activeRate))
    return true;
  markFailed(result, SolveStatus::InvalidInput, "the rate of the additional task is not finite", n,
             static_cast<int>(jacobian.rows()));
  return false;
}

int beginTwoRowPrioritySolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                             const TaskBlock& extra, VelocitySolution& result) {
  checkMainTask(jacobian, taskRate);
  const int n = static_cast<int>(jacobian.cols());
  if (extra.rows() > 0)
    checkTaskBlock(extra, n);
  beginSolve(result, true);
  if (jacobian.rows() != 2 || n < 2)
    return -2;
  int row = -1;
  bool several = false;
  extra.forEachRow([&](int i) {
    if (!(extra.weights[i] > 0.0))
      return;
    several = several || row >= 0;
    row = i;
  });
  return several ? -2 : row;
}

void factorForResult(SvdInverse& svd, const Eigen::MatrixXd& matrix, double tolerance,
                     VelocitySolution& result) {
  svd.compute(matrix, tolerance);
  result.singularValues = svd.singularValues();
  result.rank = svd.rank();
  result.metSingularity = svd.rank() < std::min(matrix.rows(), matrix.cols());
}

void checkLambda(double lambda, const char* what) {
  if (!std::isfinite(lambda) || lambda < 0.0)
    throw std::invalid_argument(std::string(what) + " must be a finite number >= 0");
}

void setRankFromSingularValues(VelocitySolution& result, int rows, int cols, double tolerance,
                               double* usedTolerance) {
  const double tol =
      tolerance < 0.0 ? defaultRankTolerance(result.singularValues, rows, cols) : tolerance;
  int rank = 0;
  for (int i = 0; i < result.singularValues.size(); ++i)
    if (result.singularValues[i] > tol)
      ++rank;
  result.rank = rank;
  result.metSingularity = rank < std::min(rows, cols);
  if (usedTolerance)
    *usedTolerance = tol;
}

namespace {

// Singular values of a J with two rows, descending, in closed form (twoRowSingularValues()).
void closedFormSingularValues(const Eigen::MatrixXd& jacobian, Eigen::VectorXd& values) {
  // Plain loops over the column-major entries (row 0 at even, row 1 at odd offsets): for a
  // handful of columns Eigen's dynamic-size reductions cost more than the arithmetic.
  const double* entries = jacobian.data();
  const Eigen::Index cols = jacobian.cols();
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  for (Eigen::Index j = 0; j < cols; ++j) {
    const double top = entries[2 * j];
    const double bottom = entries[2 * j + 1];
    a += top * top;
    b += top * bottom;
    c += bottom * bottom;
  }
  values.resize(2);
  twoRowSingularValues(TwoRowMap<Eigen::Dynamic>(entries, 2, cols), a, b, c, values[0], values[1]);
}

}  // namespace

void computeSingularValues(Eigen::JacobiSVD<Eigen::MatrixXd>& svd, const Eigen::MatrixXd& jacobian,
                           VelocitySolution& result) {
  if (jacobian.rows() == 2 && jacobian.cols() >= 2) {
    closedFormSingularValues(jacobian, result.singularValues);
  } else {
    svd.compute(jacobian, 0);
    result.singularValues = svd.singularValues();
  }
  setRankFromSingularValues(result, static_cast<int>(jacobian.rows()),
                            static_cast<int>(jacobian.cols()), -1.0);
}

}  // namespace detail
}  // namespace redlab
