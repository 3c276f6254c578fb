#include "redlab/methods/solvers/singularity_robust_priority.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "methods/solvers/solver_support.h"
#include "methods/solvers/two_row_inverse.h"

namespace redlab {
namespace {

// The planar position task (m = 2) with one secondary row, as a run of the book's
// arms with an orientation or obstacle row solves it at every step, in two passes over the
// columns: J_lambda x-dot = J^T (U diag(g) U^T x-dot), (J_c)_lambda z-dot = c^T z-dot / (|c|^2 +
// lambda^2) for the row c (row `row` of J_c), and P w = w - J^+ (J w), never the
// n x n projector. With k = z-dot / (|c|^2 + lambda^2) and W = U diag(1 / sigma^2) U^T
// undamped, q-dot = J^T (g x-dot - k W J c^T) + k c^T, so the second pass writes q-dot, J_lambda
// x-dot and the task error at once. False when J is declined by TwoRowInverse or a rate is not
// finite; then nothing in `result` may be used.
template <int N>
bool solveRobustTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                        const TaskBlock& extra, int row,
                        const SingularityRobustPriorityOptions& options,
                        SingularityRobustPriorityResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  result.secondaryRows = 1;
  const double secondaryRate = extra.desiredRate[row];
  const detail::TaskRowMap<N> secondary = detail::taskRow<N>(extra, row);
  detail::TwoRowInverse<N> main;
  detail::TwoRowPrioritySums sums;
  if (!detail::beginSecondaryTwoRows(rows, taskRate, secondary, secondaryRate,
                                     options.rankTolerance, main, sums, result))
    return false;
  const double squared = sums.squaredRow;
  result.secondaryRank = detail::singleRowKept(squared, squared, n, options.rankTolerance) ? 1 : 0;
  const double lambda = options.lambda;
  const double gain = lambda > 0.0                ? 1.0 / (squared + lambda * lambda)
                      : result.secondaryRank == 1 ? 1.0 / squared
                                                  : 0.0;
  const double along = gain * secondaryRate;
  const Eigen::Vector2d rate(taskRate[0], taskRate[1]);
  const Eigen::Vector2d multiplier = main.inverseGram(lambda) * rate;  // J_lambda = J^T (.)
  const Eigen::Vector2d combined = multiplier - main.inverseGram(0.0) * sums.onRows * along;
  result.particularRate.resize(n);
  detail::FixedVectorMap<N> particular(result.particularRate.data(), n);
  result.jointRates.resize(n);
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  double error0 = -rate[0];
  double error1 = -rate[1];
  for (Eigen::Index j = 0; j < n; ++j) {
    const double top = rows(0, j);
    const double bottom = rows(1, j);
    particular[j] = top * multiplier[0] + bottom * multiplier[1];
    const double value = top * combined[0] + bottom * combined[1] + along * secondary[j];
    rates[j] = value;
    error0 += top * value;
    error1 += bottom * value;
  }
  result.taskError.resize(2);
  result.taskError << error0, error1;
  return true;
}

}  // namespace

SingularityRobustPrioritySolver::SingularityRobustPrioritySolver(
    SingularityRobustPriorityOptions options) {
  setOptions(options);
}

void SingularityRobustPrioritySolver::setOptions(const SingularityRobustPriorityOptions& options) {
  detail::checkLambda(options.lambda, "the lambda of srpriority");
  options_ = options;
}

void SingularityRobustPrioritySolver::solve(const Eigen::MatrixXd& jacobian,
                                            const Eigen::VectorXd& taskRate, const TaskBlock& extra,
                                            SingularityRobustPriorityResult& result) {
  const int n = static_cast<int>(jacobian.cols());
  result.secondaryRows = 0;
  result.secondaryRank = 0;
  const int row = detail::beginTwoRowPrioritySolve(jacobian, taskRate, extra, result);
  if (row == -1 && !options_.keepMatrices &&
      detail::solveMainTaskTwoRows(jacobian, taskRate, options_.rankTolerance, options_.lambda,
                                   result.particularRate, result))
    return;
  if (row >= 0 && !options_.keepMatrices) {
    const bool solved =
        n == 3
            ? solveRobustTwoRows<3>(jacobian, taskRate, extra, row, options_, result)
            : solveRobustTwoRows<Eigen::Dynamic>(jacobian, taskRate, extra, row, options_, result);
    if (solved)
      return;
  }

  if (!detail::beginPrioritySolve(jacobian, taskRate, extra, result, activeJacobian_, activeRate_))
    return;
  const int k = static_cast<int>(activeJacobian_.rows());
  result.secondaryRows = k;
  detail::factorForResult(main_, jacobian, options_.rankTolerance, result);
  main_.apply(taskRate, options_.lambda, result.particularRate);
  result.jointRates = result.particularRate;
  if (k > 0) {
    secondary_.compute(activeJacobian_, options_.rankTolerance);
    result.secondaryRank = secondary_.rank();
    secondary_.apply(activeRate_, options_.lambda, secondaryRate_);
    main_.projectOntoNullSpace(secondaryRate_);  // P (J_c)_lambda z-dot
    result.jointRates += secondaryRate_;
  }
  detail::computeTaskError(jacobian, taskRate, result);

  if (options_.keepMatrices) {
    main_.inverse(options_.lambda, result.dampedInverse);
    main_.nullProjector(result.projector);
    if (k > 0)
      secondary_.inverse(options_.lambda, result.secondaryInverse);
    else
      result.secondaryInverse.resize(n, 0);
  }
}

}  // namespace redlab
