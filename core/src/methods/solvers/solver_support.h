#pragma once
// Helpers the velocity solvers share; internal to the core library.

#include <cstddef>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab::detail {

/// Throws the std::invalid_argument that checkMainTask() reports; out of line, so that the
/// check every solve starts with stays inline and small.
[[noreturn]] void throwMainTaskMismatch(const Eigen::MatrixXd& jacobian,
                                        const Eigen::VectorXd& taskRate);

/// Throws std::invalid_argument unless x-dot has one entry per row of J and J is not empty.
inline void checkMainTask(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate) {
  if (jacobian.rows() == 0 || jacobian.cols() == 0 || taskRate.size() != jacobian.rows())
    throwMainTaskMismatch(jacobian, taskRate);
}

/// Marks `result` as failed: zero rates of size n, zero task error of size m, the message.
/// The message is copied into the storage beginSolve() reserved, so failing does not allocate.
void markFailed(VelocitySolution& result, SolveStatus status, const char* message, int n, int m);

/// True (and marks the result InvalidInput) when J or x-dot holds NaN or infinity.
bool rejectNonFinite(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                     VelocitySolution& result);

/// e = J q-dot - x-dot into result.taskError.
void computeTaskError(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                      VelocitySolution& result);

/// J_c q-dot - z-dot^d of an additional task into `extraError`.
void computeExtraError(const TaskBlock& extra, const Eigen::VectorXd& jointRates,
                       Eigen::VectorXd& extraError);

/// The rows of `extra` with a positive weight into (`jacobian`, `rate`): the secondary task of
/// the task-priority methods, which do not use the weights otherwise. Zero rows for none.
void selectActiveRows(const TaskBlock& extra, int cols, Eigen::MatrixXd& jacobian,
                      Eigen::VectorXd& rate);

/// The common start of the task-priority solvers: checks sizes (throws), resets `result`,
/// rejects non-finite input, and takes the active rows of `extra`. False when `result` has
/// been marked failed.
bool beginPrioritySolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                        const TaskBlock& extra, VelocitySolution& result,
                        Eigen::MatrixXd& activeJacobian, Eigen::VectorXd& activeRate);

/// The start of a task-priority solve that may take the closed form for two rows: checks sizes
/// (throws) and resets `result`, without the finiteness scans and the copy of the active rows
/// that beginPrioritySolve() makes (the fast path tests finiteness on the sums it forms).
/// Returns the index of the one row of `extra` with a positive weight, -1 when no row has one,
/// and -2 when more rows have one or J has not two rows and two columns or more.
int beginTwoRowPrioritySolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                             const TaskBlock& extra, VelocitySolution& result);

/// Factors `matrix` (J_e, or J_e scaled by weights) into `svd` and reports its singular
/// values, rank and metSingularity in `result`, as the methods beyond chapter 2 all do.
void factorForResult(SvdInverse& svd, const Eigen::MatrixXd& matrix, double tolerance,
                     VelocitySolution& result);

/// Throws std::invalid_argument unless `lambda` is finite and >= 0; `what` names it.
void checkLambda(double lambda, const char* what);

/// Counts singular values above `tolerance` (negative: the default tolerance) into
/// result.rank and sets result.metSingularity.
void setRankFromSingularValues(VelocitySolution& result, int rows, int cols, double tolerance,
                               double* usedTolerance = nullptr);

/// Fills singular values, rank and metSingularity with `svd` as workspace (values only, no
/// factors), for the optional diagnostics of the solvers that do not need an SVD themselves.
/// A J of two rows (the planar position task) takes a closed form and leaves `svd` unused.
void computeSingularValues(Eigen::JacobiSVD<Eigen::MatrixXd>& svd, const Eigen::MatrixXd& jacobian,
                           VelocitySolution& result);

/// Every failure message of the solvers fits in this many characters.
constexpr std::size_t kMessageCapacity = 256;

/// Resets the shared fields before a solve; keeps storage so warmed-up solves do not allocate.
/// The message storage is reserved on a result's first solve, so that the first singular
/// posture met later in a control loop can be reported without touching the heap.
inline void beginSolve(VelocitySolution& result, bool keepSingularValues) {
  result.status = SolveStatus::Ok;
  result.message.clear();
  if (result.message.capacity() < kMessageCapacity)
    result.message.reserve(kMessageCapacity);
  result.rank = -1;
  result.metSingularity = false;
  if (!keepSingularValues)
    result.singularValues.resize(0);
}

}  // namespace redlab::detail
