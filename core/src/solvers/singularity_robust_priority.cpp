#include "redlab/solvers/singularity_robust_priority.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers/solver_support.h"
#include "solvers/two_row_inverse.h"

namespace redlab {
namespace {

// The planar position task (m = 2) with at most one secondary row, as a run of the book's
// arms with an orientation or obstacle row solves it at every step, in fixed-size arithmetic:
// J_lambda x-dot = J^T (U diag(g) U^T x-dot), (J_c)_lambda z-dot = c^T z-dot / (|c|^2 +
// lambda^2) for the row c (row `row` of J_c; -1: none), and P w = w - J^+ (J w), never the
// n x n projector. False when J is declined by TwoRowInverse or a rate is not finite; then
// nothing in `result` may be used.
template <int N>
bool solveRobustTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                        const TaskBlock& extra, int row,
                        const SingularityRobustPriorityOptions& options,
                        SingularityRobustPriorityResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  detail::TwoRowInverse<N> main;
  const double secondaryRate = row >= 0 ? extra.desiredRate[row] : 0.0;
  if (!detail::beginPriorityTwoRows(rows, taskRate, secondaryRate, options.rankTolerance,
                                    options.lambda, main, result.particularRate, result))
    return false;
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  result.secondaryRows = row >= 0 ? 1 : 0;
  result.secondaryRank = 0;
  if (row >= 0) {
    const detail::TaskRowMap<N> secondary = detail::taskRow<N>(extra, row);
    // One pass over the (strided) row for |c|^2 and J c^T, one to add P (along c^T): for these
    // lengths the passes, not the arithmetic, are the cost.
    double squared = 0.0;
    double onRows0 = 0.0;
    double onRows1 = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double entry = secondary[j];
      squared += entry * entry;
      onRows0 += rows(0, j) * entry;
      onRows1 += rows(1, j) * entry;
    }
    // The `pinv` tolerance of one row: max(1, n) |c| epsilon.
    const double tolerance =
        options.rankTolerance >= 0.0
            ? options.rankTolerance
            : static_cast<double>(n) * std::sqrt(squared) * std::numeric_limits<double>::epsilon();
    result.secondaryRank = std::sqrt(squared) > tolerance ? 1 : 0;
    const double lambda = options.lambda;
    const double gain = lambda > 0.0                ? 1.0 / (squared + lambda * lambda)
                        : result.secondaryRank == 1 ? 1.0 / squared
                                                    : 0.0;
    const double along = gain * secondaryRate;
    // P (along c^T) = along (c^T - J^T W (J c^T)), W = U diag(1 / sigma^2) U^T undamped.
    const Eigen::Vector2d back = main.inverseGram(0.0) * Eigen::Vector2d(onRows0, onRows1) * along;
    for (Eigen::Index j = 0; j < n; ++j)
      rates[j] += along * secondary[j] - (rows(0, j) * back[0] + rows(1, j) * back[1]);
  }
  detail::twoRowTaskError(rows, taskRate, result);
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
  if (row >= -1 && !options_.keepMatrices) {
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
