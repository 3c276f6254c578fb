#include "redlab/solvers/weighted_least_norm.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solvers/solver_support.h"

namespace redlab {

void computeJointLimitWeights(const ArmModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd* previousMagnitude, JointLimitWeights& out) {
  const int n = model.dof();
  if (q.size() != n)
    throw std::invalid_argument("the posture has " + std::to_string(q.size()) +
                                " entries, the arm has " + std::to_string(n) + " joints");
  const bool compare = previousMagnitude && previousMagnitude->size() == n;
  out.weights.setOnes(n);
  out.gradient.setZero(n);
  out.failedJoint = -1;
  out.message.clear();
  for (int i = 0; i < n; ++i) {
    const std::optional<JointLimits>& limits = model.joints[i].limits;
    if (!limits || !limits->twoSided())
      continue;
    const double upper = limits->upper;
    const double lower = limits->lower;
    if (!(q[i] < upper && q[i] > lower)) {
      out.failedJoint = i;
      out.message = "joint " + std::to_string(i + 1) +
                    " is at or beyond its limit, where the criterion H of wln is undefined";
      return;
    }
    const double range = upper - lower;
    const double toUpper = upper - q[i];
    const double fromLower = q[i] - lower;
    // dH/dq_i of H_i = range^2 / (4 (upper - q)(q - lower)).
    out.gradient[i] = range * range * (2.0 * q[i] - upper - lower) /
                      (4.0 * toUpper * toUpper * fromLower * fromLower);
    const double magnitude = std::abs(out.gradient[i]);
    // Moving away from a limit the weight returns to 1, so the joint is free to come back.
    if (!compare || magnitude >= (*previousMagnitude)[i])
      out.weights[i] = 1.0 + magnitude;
  }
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
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  if (weights.size() == 0)
    result.weights.setOnes(n);
  else
    result.weights = weights;
  if (!result.weights.allFinite() || (result.weights.array() <= 0.0).any()) {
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
