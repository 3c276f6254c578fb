#pragma once
// Helpers the velocity solvers share; internal to the core library.

#include <string>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/solvers/velocity_solution.h"

namespace redlab::detail {

/// Throws std::invalid_argument unless x-dot has one entry per row of J and J is not empty.
void checkMainTask(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate);

/// Marks `result` as failed: zero rates of size n, zero task error of size m, the message.
void markFailed(VelocitySolution& result, SolveStatus status, std::string message, int n, int m);

/// True (and marks the result InvalidInput) when J or x-dot holds NaN or infinity.
bool rejectNonFinite(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                     VelocitySolution& result);

/// e = J q-dot - x-dot into result.taskError.
void computeTaskError(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                      VelocitySolution& result);

/// Counts singular values above `tolerance` (negative: the default tolerance) into
/// result.rank and sets result.metSingularity.
void setRankFromSingularValues(VelocitySolution& result, int rows, int cols, double tolerance,
                               double* usedTolerance = nullptr);

/// Fills singular values, rank and metSingularity with `svd` as workspace (values only, no
/// factors), for the optional diagnostics of the solvers that do not need an SVD themselves.
void computeSingularValues(Eigen::JacobiSVD<Eigen::MatrixXd>& svd,
                           const Eigen::MatrixXd& jacobian, VelocitySolution& result);

}  // namespace redlab::detail

namespace redlab::detail {

/// Resets the shared fields before a solve; keeps storage so warmed-up solves do not allocate.
inline void beginSolve(VelocitySolution& result, bool keepSingularValues) {
  result.status = SolveStatus::Ok;
  result.message.clear();
  result.rank = -1;
  result.metSingularity = false;
  if (!keepSingularValues) result.singularValues.resize(0);
}

}  // namespace redlab::detail
