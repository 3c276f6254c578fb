#pragma once
/// \file
/// Task priority (Nakamura, Hanafusa and Yoshikawa, "Task-priority based redundancy control of
/// robot manipulators", Int. J. Robotics Research 6(2), 1987), beyond chapter 2.

#include <Eigen/Core>

#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {

/// Options of TaskPrioritySolver.
struct TaskPriorityOptions {
  /// Damps only the inverse of J_c P; 0 uses (J_c P)^+. Must be >= 0 and finite.
  double lambda{0.0};
  /// Of J^+, (J_c P)^+ and the rank tests; negative: defaultRankTolerance(), as `pinv`, with
  /// the Frobenius norm of J_c for the scale of J_c P (its own sigma_max may be rounding).
  double rankTolerance{-1.0};
  bool keepMatrices{false};  ///< Also store J^+, P, J_c P and its (damped) inverse.
};

/// Result of TaskPrioritySolver. Singular values and rank of J_e are always filled.
struct TaskPriorityResult : VelocitySolution {
  int secondaryRows{0};  ///< Active rows k of J_c (weight > 0); 0 means no secondary task.
  int secondaryRank{0};  ///< Rank of J_c P.
  /// J_c P has full row rank k, so the secondary task is met exactly (with lambda = 0).
  bool secondaryFullRank{true};
  Eigen::VectorXd particularRate{};  ///< J^+ x-dot.
  // With keepMatrices:
  Eigen::MatrixXd pseudoInverse{};     ///< J^+ (n x m).
  Eigen::MatrixXd projector{};         ///< P = I - J^+ J (n x n).
  Eigen::MatrixXd projectedTask{};     ///< J_c P (k x n).
  Eigen::MatrixXd projectedInverse{};  ///< (J_c P)_lambda (n x k).
};

/// q-dot = J^+ x-dot + (J_c P)_lambda (z-dot - J_c J^+ x-dot), P = I - J^+ J.
///
/// The secondary task z-dot = J_c q-dot (its rows of positive weight) is met as far as the
/// null space of J allows; the main task is met exactly wherever J has full rank. Where J_c P
/// loses rank (an algorithmic singularity) the undamped inverse grows without bound; lambda >
/// 0 damps it. With J_c = I the product J_c P = P is rank-deficient by construction, and the
/// result for lambda = 0 depends on rounding in the rank test.
class TaskPrioritySolver {
 public:
  explicit TaskPrioritySolver(TaskPriorityOptions options = {});

  const TaskPriorityOptions& options() const { return options_; }
  /// Throws std::invalid_argument for a negative or non-finite lambda.
  void setOptions(const TaskPriorityOptions& options);

  /// Throws std::invalid_argument when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const TaskBlock& extra, TaskPriorityResult& result);

 private:
  TaskPriorityOptions options_;
  SvdInverse main_;                 // of J
  SvdInverse secondary_;            // of J_c P
  Eigen::MatrixXd activeJacobian_;  // the rows of J_c with weight > 0
  Eigen::VectorXd activeRate_;
  Eigen::MatrixXd projectedTask_;
  Eigen::VectorXd residual_;
  Eigen::VectorXd correction_;
};

}  // namespace redlab
