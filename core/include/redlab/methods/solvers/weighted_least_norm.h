#pragma once
/// \file
/// Weighted least-norm joint-limit avoidance (Chan and Dubey, "A weighted least-norm solution
/// based scheme for avoiding joint limits for redundant joint manipulators", IEEE Trans.
/// Robotics and Automation 11(2), 1995), beyond chapter 2.

#include <string>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// The joint weights of the method at one posture.
struct JointLimitWeights {
  Eigen::VectorXd weights{};   ///< w_i >= 1 (n).
  Eigen::VectorXd gradient{};  ///< dH/dq_i (n); 0 for joints without both limits.
  int failedJoint{-1};         ///< 0-based joint at or beyond a limit, or -1.
  std::string message{};       ///< Why the weights could not be formed; empty when they were.

  bool ok() const { return failedJoint < 0; }
};

/// Weights of Chan and Dubey from the performance criterion
/// H(q) = sum_i (q_max,i - q_min,i)^2 / (4 (q_max,i - q_i)(q_i - q_min,i)) over the joints
/// with both limits: w_i = 1 + |dH/dq_i| while |dH/dq_i| is not decreasing (the joint moves
/// toward a limit), else 1. `previousMagnitude` holds |dH/dq| of the previous step; nullptr
/// (a single solve, or a run's first step) counts every joint as not decreasing. A joint with
/// both limits at or beyond one of them leaves H undefined: out.failedJoint names it.
void computeJointLimitWeights(const ArmModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd* previousMagnitude, JointLimitWeights& out);

/// Options of WeightedLeastNormSolver.
struct WeightedLeastNormOptions {
  double rankTolerance{-1.0};  ///< Of (J W^-1/2)^+; negative: as `pinv`.
  bool keepMatrices{false};    ///< Also store W and the weighted inverse.
};

/// Result of WeightedLeastNormSolver. Singular values and rank of J W^-1/2 are filled.
struct WeightedLeastNormResult : VelocitySolution {
  Eigen::VectorXd weights{};  ///< diag(W) used.
  // With keepMatrices:
  Eigen::MatrixXd weightedInverse{};  ///< W^-1 J^T (J W^-1 J^T)^-1 (n x m).
};

/// q-dot = W^-1 J^T (J W^-1 J^T)^-1 x-dot, the least-norm solution in the metric W.
///
/// It is evaluated as W^-1/2 (J W^-1/2)^+ x-dot, equal wherever J has full rank, and at rank
/// < m the minimum-norm answer that `pinv` gives (Example 2.2 (b)); with W = I it is `pinv`.
class WeightedLeastNormSolver {
 public:
  explicit WeightedLeastNormSolver(WeightedLeastNormOptions options = {});

  const WeightedLeastNormOptions& options() const { return options_; }
  void setOptions(const WeightedLeastNormOptions& options) { options_ = options; }

  /// `weights` holds diag(W), n entries >= 1 (empty: W = I). Throws std::invalid_argument
  /// when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const Eigen::VectorXd& weights, WeightedLeastNormResult& result);

 private:
  WeightedLeastNormOptions options_;
  SvdInverse svd_;
  Eigen::MatrixXd scaled_;  // J W^-1/2
  Eigen::VectorXd scale_;   // diag(W^-1/2); on the two-row path diag(W^-1)
};

}  // namespace redlab
