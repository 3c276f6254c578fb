#pragma once
/// \file
/// Pseudo-inverse plus null-space projection of a secondary vector (Eq. 2.19-2.21), and its
/// damped variant used for kinematic optimization (Eq. 2.94-2.97).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// Options of NullSpaceProjectionSolver.
struct NullSpaceProjectionOptions {
  /// 0 uses the exact SVD pseudo-inverse (Eq. 2.16); lambda > 0 uses the damped inverse
  /// (J^T J + lambda^2 I)^-1 J^T for both terms, as Example 2.8 does (Eq. 2.94-2.97).
  double lambda{0.0};
  /// Rank tolerance of the exact pseudo-inverse; negative selects defaultRankTolerance().
  double rankTolerance{-1.0};
  /// Also store J^+ and the projector I - J^+ J in the result.
  bool keepMatrices{false};
};

/// Result of NullSpaceProjectionSolver: q-dot = particular + homogeneous.
struct NullSpaceProjectionResult : VelocitySolution {
  Eigen::VectorXd particularRate{};   ///< q-dot_p = J^+ x-dot (Eq. 2.15).
  Eigen::VectorXd homogeneousRate{};  ///< q-dot_N = (I - J^+ J) v (Eq. 2.20).
  Eigen::MatrixXd pseudoInverse{};    ///< With keepMatrices.
  Eigen::MatrixXd projector{};        ///< I - J^+ J, with keepMatrices.
};

/// q-dot = J^+ x-dot + (I - J^+ J) v (Eq. 2.19-2.20). The caller chooses v; for gradient
/// projection v = -k grad Phi(q) (Eq. 2.21), see gradientProjectionVector() in costs.h.
/// With the exact pseudo-inverse J (I - J^+ J) = 0, so v never disturbs the end-effector.
class NullSpaceProjectionSolver {
 public:
  explicit NullSpaceProjectionSolver(NullSpaceProjectionOptions options = {});

  const NullSpaceProjectionOptions& options() const { return options_; }
  /// Throws std::invalid_argument for a negative or non-finite lambda.
  void setOptions(const NullSpaceProjectionOptions& options);

  /// `secondary` is v (n entries). Throws std::invalid_argument when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const Eigen::VectorXd& secondary, NullSpaceProjectionResult& result);
  NullSpaceProjectionResult solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                  const Eigen::VectorXd& secondary);

 private:
  /// Writes J^+ y into `out` (n) with the configured inverse.
  void applyInverse(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& y,
                    Eigen::VectorXd& out);

  NullSpaceProjectionOptions options_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::MatrixXd gram_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd scratchM_;
  Eigen::VectorXd scratchN_;
  Eigen::VectorXd jv_;
  double tolerance_{0.0};
};

}  // namespace redlab
