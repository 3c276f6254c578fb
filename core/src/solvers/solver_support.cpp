#include "solvers/solver_support.h"

#include <stdexcept>

#include "redlab/jacobian_analysis.h"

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

void checkMainTask(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate) {
  if (jacobian.rows() == 0 || jacobian.cols() == 0)
    throw std::invalid_argument("the Jacobian is empty");
  if (taskRate.size() != jacobian.rows())
    throw std::invalid_argument("the task rate has " + std::to_string(taskRate.size()) +
                                " entries, the Jacobian has " + std::to_string(jacobian.rows()) +
                                " rows");
}

void markFailed(VelocitySolution& result, SolveStatus status, std::string message, int n,
                int m) {
  result.status = status;
  result.message = std::move(message);
  result.jointRates.setZero(n);
  result.taskError.setZero(m);
}

bool rejectNonFinite(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                     VelocitySolution& result) {
  if (jacobian.allFinite() && taskRate.allFinite()) return false;
  markFailed(result, SolveStatus::InvalidInput, "the Jacobian or task rate is not finite",
             static_cast<int>(jacobian.cols()), static_cast<int>(jacobian.rows()));
  return true;
}

void computeTaskError(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                      VelocitySolution& result) {
  result.taskError.resize(jacobian.rows());
  result.taskError.noalias() = jacobian * result.jointRates;
  result.taskError -= taskRate;
}

void setRankFromSingularValues(VelocitySolution& result, int rows, int cols, double tolerance,
                               double* usedTolerance) {
  const double tol =
      tolerance < 0.0 ? defaultRankTolerance(result.singularValues, rows, cols) : tolerance;
  int rank = 0;
  for (int i = 0; i < result.singularValues.size(); ++i)
    if (result.singularValues[i] > tol) ++rank;
  result.rank = rank;
  result.metSingularity = rank < std::min(rows, cols);
  if (usedTolerance) *usedTolerance = tol;
}

void computeSingularValues(Eigen::JacobiSVD<Eigen::MatrixXd>& svd,
                           const Eigen::MatrixXd& jacobian, VelocitySolution& result) {
  svd.compute(jacobian, 0);
  result.singularValues = svd.singularValues();
  setRankFromSingularValues(result, static_cast<int>(jacobian.rows()),
                            static_cast<int>(jacobian.cols()), -1.0);
}

}  // namespace detail
}  // namespace redlab
