#pragma once
/// \file
/// The augmented (extended) Jacobian method (Eq. 2.33-2.36).

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {

/// Options of AugmentedJacobianSolver.
struct AugmentedJacobianOptions {
  /// J_a counts as singular when its reciprocal condition number estimate is below this.
  double reciprocalConditionLimit{1e-10};
  /// Also compute the singular values and rank of J_e.
  bool computeSingularValues{false};
  /// Also store J_a and J_a^-1 (Eq. 2.39-2.40) in the result.
  bool keepMatrices{false};
};

/// Result of AugmentedJacobianSolver.
struct AugmentedJacobianResult : VelocitySolution {
  Eigen::VectorXd extraError{};         ///< J_c q-dot - z-dot^d (r entries).
  double determinant{0.0};              ///< det(J_a); zero at every singularity of J_a.
  double reciprocalCondition{0.0};      ///< Estimate of 1/cond(J_a).
  Eigen::MatrixXd augmentedJacobian{};  ///< J_a, with keepMatrices.
  Eigen::MatrixXd inverse{};            ///< J_a^-1, with keepMatrices and status Ok.
};

/// q-dot = J_a^-1 [x-dot; z-dot] with J_a = [J_e; J_c] square (Eq. 2.35-2.36). The additional
/// task must have exactly r = n - m rows (the method's restriction); otherwise the status is
/// InvalidInput. Weights of the block are ignored: every row is a hard equation.
///
/// When J_a is singular the solver does not return garbage: it reports
/// KinematicSingularity if J_e itself lost rank, else AlgorithmicSingularity (the conflict
/// between main and additional task that Sec. 2.2.1.2 warns of), with zero rates.
class AugmentedJacobianSolver {
 public:
  explicit AugmentedJacobianSolver(AugmentedJacobianOptions options = {});

  const AugmentedJacobianOptions& options() const { return options_; }
  void setOptions(const AugmentedJacobianOptions& options) { options_ = options; }

  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const TaskBlock& extra, AugmentedJacobianResult& result);
  AugmentedJacobianResult solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                const TaskBlock& extra);

 private:
  // Estimate of 1/cond_1(J_a) from lu_, without the allocations of Eigen's rcond().
  double reciprocalCondition(double augmentedNorm);
  // Rank of J_e, to tell a kinematic from an algorithmic singularity.
  int mainTaskRank(const Eigen::MatrixXd& jacobian, const AugmentedJacobianResult& result);

  AugmentedJacobianOptions options_;
  Eigen::MatrixXd augmented_;
  Eigen::VectorXd rate_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::MatrixXd conditionWorkspace_;
  Eigen::VectorXd transposedScratch_;
  Eigen::JacobiSVD<Eigen::MatrixXd> probe_;  // for computeSingularValues and singular J_a
};

}  // namespace redlab
