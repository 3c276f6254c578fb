#include "redlab/solvers/task_priority.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers/solver_support.h"

namespace redlab {
namespace {

// The `pinv` tolerance max(rows, cols) sigma_max epsilon, with the scale of J_c for sigma_max:
// J_c P is never larger than J_c, and where the projection cancels it to rounding (Example
// 2.3 at q2 = pi/2) its own sigma_max is rounding too, against which the rest would count as
// full rank and be inverted to 1e15.
double projectedTolerance(const Eigen::MatrixXd& taskJacobian, double given) {
  if (given >= 0.0)
    return given;
  const double size = static_cast<double>(std::max(taskJacobian.rows(), taskJacobian.cols()));
  return size * taskJacobian.norm() * std::numeric_limits<double>::epsilon();
}

}  // namespace

TaskPrioritySolver::TaskPrioritySolver(TaskPriorityOptions options) {
  setOptions(options);
}

void TaskPrioritySolver::setOptions(const TaskPriorityOptions& options) {
  detail::checkLambda(options.lambda, "the lambda of priority");
  options_ = options;
}

void TaskPrioritySolver::solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                               const TaskBlock& extra, TaskPriorityResult& result) {
  const int n = static_cast<int>(jacobian.cols());
  result.secondaryRows = 0;
  result.secondaryRank = 0;
  result.secondaryFullRank = true;
  if (!detail::beginPrioritySolve(jacobian, taskRate, extra, result, activeJacobian_, activeRate_))
    return;

  detail::factorForResult(main_, jacobian, options_.rankTolerance, result);
  main_.apply(taskRate, 0.0, result.particularRate);
  result.jointRates = result.particularRate;

  const int k = static_cast<int>(activeJacobian_.rows());
  result.secondaryRows = k;
  if (k > 0) {
    // The secondary task acts only through P: (J_c P)_lambda (z-dot - J_c J^+ x-dot). J_c P =
    // J_c - (J_c v_i) v_i^T over the kept directions, without the n x n projector.
    projectedTask_ = activeJacobian_;
    main_.projectRows(projectedTask_);
    secondary_.compute(projectedTask_, projectedTolerance(activeJacobian_, options_.rankTolerance));
    result.secondaryRank = secondary_.rank();
    result.secondaryFullRank = secondary_.rank() == k;
    residual_ = activeRate_;
    residual_.noalias() -= activeJacobian_ * result.particularRate;
    secondary_.apply(residual_, options_.lambda, correction_);
    result.jointRates += correction_;
  }
  detail::computeTaskError(jacobian, taskRate, result);

  if (options_.keepMatrices) {
    main_.inverse(0.0, result.pseudoInverse);
    main_.nullProjector(result.projector);
    result.projectedTask = k > 0 ? projectedTask_ : Eigen::MatrixXd(0, n);
    if (k > 0)
      secondary_.inverse(options_.lambda, result.projectedInverse);
    else
      result.projectedInverse.resize(n, 0);
  }
}

}  // namespace redlab
