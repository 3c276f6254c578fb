#include "redlab/methods/solvers/weighted_least_norm.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "methods/solvers/solver_support.h"
#include "methods/solvers/two_row_inverse.h"

namespace redlab {
namespace {

constexpr double kLargestWeight = std::numeric_limits<double>::max();

// The planar position task (m = 2) in fixed-size arithmetic, without a square root: J' = J
// W^-1/2 is factored through G = J W^-1 J^T (the columns weighted by 1 / w_j, into
// `inverseWeights`), and q-dot = W^-1/2 J'^T (G^-1 x-dot) = W^-1 J^T (G^-1 x-dot). False when
// J' is declined by TwoRowInverse or J or x-dot is not finite (a NaN in J reaches G); then
// nothing in `result` may be used.
template <int N>
bool solveWeightedTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                          double tolerance, Eigen::VectorXd& inverseWeights,
                          WeightedLeastNormResult& result) {
  const Eigen::Index n = jacobian.cols();
  inverseWeights.resize(n);
  detail::FixedVectorMap<N> scales(inverseWeights.data(), n);
  scales = Eigen::Map<const Eigen::Matrix<double, N, 1>>(result.weights.data(), n).cwiseInverse();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  detail::TwoRowInverse<N> factor;
  if (!std::isfinite(taskRate[0] + taskRate[1]) ||
      !factor.factorScaled(rows, inverseWeights.data(), tolerance))
    return false;
  factor.report(result);
  const Eigen::Vector2d back = factor.inverseGram(0.0) * Eigen::Vector2d(taskRate[0], taskRate[1]);
  result.jointRates.resize(n);
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  // One pass: the lazy product is formed entry by entry, so no temporary holds J^T back.
  rates = rows.transpose().lazyProduct(back).cwiseProduct(scales);
  detail::twoRowTaskError(rows, taskRate, result);
  return true;
}

}  // namespace

void computeJointLimitWeights(const ArmModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd* previousMagnitude, JointLimitWeights& out) {
  const int n = model.dof();
  if (q.size() != n)
    throw std::invalid_argument("the posture has " + std::to_string(q.size()) +
                                " entries, the arm has " + std::to_string(n) + " joints");
  out.failedJoint = -1;
  out.message.clear();
  // dH/dq_i of H_i = range^2 / (4 (upper - q)(q - lower)) is range^2 (2 q - upper - lower) over
  // 4 (upper - q)^2 (q - lower)^2. The numerators go into `gradient` and the denominators into
  // `weights` first (0 over 1 for a joint without both limits), so that the n divisions run
  // packed in one expression rather than one by one in the loop.
  out.gradient.resize(n);
  out.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    const std::optional<JointLimits>& limits = model.joints[i].limits;
    if (!limits || !limits->twoSided()) {
      out.gradient[i] = 0.0;
      out.weights[i] = 1.0;
      continue;
    }
    const double upper = limits->upper;
    const double lower = limits->lower;
    if (!(q[i] < upper && q[i] > lower)) {
      out.gradient.setZero();
      out.weights.setOnes();
      out.failedJoint = i;
      out.message = "joint " + std::to_string(i + 1) +
                    " is at or beyond its limit, where the criterion H of wln is undefined";
      return;
    }
    const double range = upper - lower;
    const double toUpper = upper - q[i];
    const double fromLower = q[i] - lower;
    out.gradient[i] = range * range * (2.0 * q[i] - upper - lower);
    out.weights[i] = 4.0 * toUpper * toUpper * fromLower * fromLower;
  }
  out.gradient.array() /= out.weights.array();
  // Moving away from a limit the weight returns to 1, so the joint is free to come back. A
  // joint without both limits has gradient 0 and weight 1 + 0.
  const auto magnitude = out.gradient.array().abs();
  if (previousMagnitude && previousMagnitude->size() == n)
    out.weights = (magnitude >= previousMagnitude->array()).select(1.0 + magnitude, 1.0);
  else
    out.weights = 1.0 + magnitude;
}

WeightedLeastNormSolver::WeightedLeastNormSolver(WeightedLeastNormOptions options)
    : options_(options) {}

void WeightedLeastNormSolver::solve(const Eigen::MatrixXd& jacobian,
                                    const Eigen::VectorXd& taskRate, const Eigen::VectorXd& weights,
                                    WeightedLeastNormResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  const int n = static_cast<int>(jacobian.cols());
  const int m = static_cast<int>(jacobian.rows());
  if (weights.size() != 0 && weights.size() != n)
    throw std::invalid_argument("wln needs one weight per joint, got " +
                                std::to_string(weights.size()));
  detail::beginSolve(result, true);
  if (weights.size() == 0)
    result.weights.setOnes(n);
  else
    result.weights = weights;
  // Finite and > 0 in one comparison each, which NaN fails too.
  bool weightsValid = true;
  for (int i = 0; i < n; ++i)
    weightsValid &= result.weights[i] > 0.0 && result.weights[i] <= kLargestWeight;
  if (m == 2 && n >= 2 && !options_.keepMatrices && weightsValid) {
    const double tolerance = options_.rankTolerance;
    const bool solved =
        n == 3
            ? solveWeightedTwoRows<3>(jacobian, taskRate, tolerance, scale_, result)
            : solveWeightedTwoRows<Eigen::Dynamic>(jacobian, taskRate, tolerance, scale_, result);
    if (solved)
      return;
  }
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  if (!weightsValid) {
    detail::markFailed(result, SolveStatus::InvalidInput, "the wln weights are not finite and > 0",
                       n, m);
    return;
  }
  scale_ = result.weights.cwiseSqrt().cwiseInverse();
  scaled_ = jacobian * scale_.asDiagonal();
  detail::factorForResult(svd_, scaled_, options_.rankTolerance, result);
  svd_.apply(taskRate, 0.0, result.jointRates);
  result.jointRates.array() *= scale_.array();
  detail::computeTaskError(jacobian, taskRate, result);
  if (options_.keepMatrices) {
    svd_.inverse(0.0, result.weightedInverse);
    result.weightedInverse = scale_.asDiagonal() * result.weightedInverse;
  }
}

}  // namespace redlab
