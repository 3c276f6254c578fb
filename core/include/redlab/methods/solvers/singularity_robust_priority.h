#pragma once
/// \file
/// Singularity-robust task priority (Chiaverini, "Singularity-robust task-priority redundancy
/// resolution for real-time kinematic control of robot manipulators", IEEE Trans. Robotics
/// and Automation 13(3), 1997), beyond chapter 2.

#include <Eigen/Core>

#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {

/// Options of SingularityRobustPrioritySolver.
struct SingularityRobustPriorityOptions {
  double lambda{0.0};          ///< One lambda >= 0 for both damped inverses; 0 uses J^+ and J_c^+.
  double rankTolerance{-1.0};  ///< Of J^+, J_c^+ and P; negative: as `pinv`.
  bool keepMatrices{false};    ///< Also store J_lambda, P and (J_c)_lambda.
};

/// Result of SingularityRobustPrioritySolver. Singular values and rank of J_e are filled.
struct SingularityRobustPriorityResult : VelocitySolution {
  int secondaryRows{0};              ///< Active rows k of J_c (weight > 0).
  int secondaryRank{0};              ///< Rank of J_c.
  Eigen::VectorXd particularRate{};  ///< J_lambda x-dot.
  // With keepMatrices:
  Eigen::MatrixXd dampedInverse{};     ///< J_lambda (n x m).
  Eigen::MatrixXd projector{};         ///< P = I - J^+ J, undamped (n x n).
  Eigen::MatrixXd secondaryInverse{};  ///< (J_c)_lambda (n x k).
};

/// q-dot = J_lambda x-dot + P (J_c)_lambda z-dot, with P = I - J^+ J.
///
/// The secondary task is resolved on its own and then projected, so (J_c P)^-1 is never
/// formed: at an algorithmic singularity, where J_a of the augmented method is singular, the
/// rates stay finite, at the price of a secondary-task error there and in general.
class SingularityRobustPrioritySolver {
 public:
  explicit SingularityRobustPrioritySolver(SingularityRobustPriorityOptions options = {});

  const SingularityRobustPriorityOptions& options() const { return options_; }
  /// Throws std::invalid_argument for a negative or non-finite lambda.
  void setOptions(const SingularityRobustPriorityOptions& options);

  /// Throws std::invalid_argument when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const TaskBlock& extra, SingularityRobustPriorityResult& result);

 private:
  SingularityRobustPriorityOptions options_;
  SvdInverse main_;
  SvdInverse secondary_;
  Eigen::MatrixXd activeJacobian_;
  Eigen::VectorXd activeRate_;
  Eigen::VectorXd secondaryRate_;
};

}  // namespace redlab
