#pragma once
/// \file
/// One entry point for every velocity-level method of Sec. 2.2, chosen at run time. The CLI,
/// the position-level algorithm (Sec. 2.3, step 4) and the GUI all resolve rates through it.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/method_description.h"
#include "redlab/solvers/augmented_jacobian.h"
#include "redlab/solvers/configuration_control.h"
#include "redlab/solvers/damped_least_squares.h"
#include "redlab/solvers/null_space_projection.h"
#include "redlab/solvers/pseudo_inverse.h"
#include "redlab/solvers/row_rank_pseudo_inverse.h"
#include "redlab/tasks/task_block.h"

namespace redlab {

/// Parameters of every method in one place; each method reads the fields it needs.
struct ResolverSettings {
  Method method{Method::DampedLeastSquares};
  double lambda{0.1};  ///< lambda of damped least squares (Eq. 2.47)
  /// The null-space method's lambda: > 0 selects the damped inverse of Eq. 2.96 (Example 2.8),
  /// 0 the exact SVD pseudo-inverse.
  double nullSpaceLambda{0.0};
  double rankTolerance{-1.0};     ///< Of the SVD pseudo-inverse; negative is the default.
  Eigen::VectorXd mainWeights{};  ///< diag(W_e) for configuration control; empty: ones.
  Eigen::VectorXd
      dampingWeights{};  ///< diag(W_v) for configuration control; empty: kDefaultDampingWeight.
  bool computeSingularValues{false};  ///< Ask every method for the singular values of J_e.
  bool keepMatrices{false};           ///< Keep the method's matrices for display.
};

/// The union of what the methods report.
struct Resolution : VelocitySolution {
  Method method{Method::DampedLeastSquares};
  Eigen::VectorXd extraError{};       ///< J_c q-dot - z-dot^d when an additional task was given.
  Eigen::VectorXd particularRate{};   ///< Null-space method: J^+ x-dot.
  Eigen::VectorXd homogeneousRate{};  ///< Null-space method: (I - J^+ J) v.
  double determinant{0.0};            ///< Augmented Jacobian: det(J_a).
  int activeTaskRows{0};              ///< Configuration control: rows with weight > 0.
  // With keepMatrices:
  Eigen::MatrixXd inverse{};    ///< J^+ (pinv, rowrank, nullspace), damped inverse, J_a^-1.
  Eigen::MatrixXd augmented{};  ///< J_a.
  Eigen::MatrixXd projector{};  ///< I - J^+ J (null-space method).
  Eigen::MatrixXd u{};          ///< SVD factors (pinv).
  Eigen::MatrixXd v{};
  Eigen::MatrixXd normalMatrix{};  ///< Configuration control: the matrix of Eq. 2.59.
};

/// Dispatches to the solver the settings name; keeps one workspace per method.
class VelocityResolver {
 public:
  explicit VelocityResolver(ResolverSettings settings = {});

  const ResolverSettings& settings() const { return settings_; }
  /// Throws std::invalid_argument (naming the parameter) for values no method accepts.
  void setSettings(const ResolverSettings& settings);

  /// Resolves J_e q-dot = x-dot with the chosen method. `extra` holds the additional tasks
  /// (zero rows for none; the augmented method needs exactly n - m rows). `secondary` is v of
  /// the null-space method (empty means zero). Throws std::invalid_argument on size mismatch.
  void resolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
               const TaskBlock& extra, const Eigen::VectorXd& secondary, Resolution& out);
  Resolution resolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                     const TaskBlock& extra = {}, const Eigen::VectorXd& secondary = {});

 private:
  ResolverSettings settings_;
  PseudoInverseSolver pinv_;
  RowRankPseudoInverseSolver rowRank_;
  NullSpaceProjectionSolver nullSpace_;
  AugmentedJacobianSolver augmented_;
  DampedLeastSquaresSolver dls_;
  ConfigurationControlSolver config_;
  PseudoInverseResult pinvResult_;
  RowRankResult rowRankResult_;
  NullSpaceProjectionResult nullSpaceResult_;
  AugmentedJacobianResult augmentedResult_;
  DampedLeastSquaresResult dlsResult_;
  ConfigurationControlResult configResult_;
  Eigen::VectorXd zeroSecondary_;
};

}  // namespace redlab
