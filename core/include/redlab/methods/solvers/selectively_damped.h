#pragma once
/// \file
/// Selectively damped least squares (Buss and Kim, "Selectively damped least squares for
/// inverse kinematics", Journal of Graphics Tools 10(3), 2005), as a rate method, beyond
/// chapter 2.

#include <Eigen/Core>

#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// The default gamma_max: pi/4 joint units per second.
inline constexpr double kDefaultGammaMax = 0.78539816339744830962;

/// Options of SelectivelyDampedSolver.
struct SelectivelyDampedOptions {
  double gammaMax{kDefaultGammaMax};  ///< Bound on max_j |q-dot_j|, > 0 and finite.
  double rankTolerance{-1.0};         ///< sigma_i at or below it are skipped; negative: as `pinv`.
};

/// Result of SelectivelyDampedSolver. Singular values and rank of J_e are filled.
struct SelectivelyDampedResult : VelocitySolution {
  /// gamma_i, the bound of each singular direction's share (0 for the skipped ones).
  Eigen::VectorXd directionBounds{};
  /// The amount M_i of joint motion per unit of task motion along u_i (0 when skipped).
  Eigen::VectorXd jointMotionRatios{};
  bool clampedTotal{false};  ///< The sum was scaled down to gamma_max.
};

/// With J = sum_i sigma_i u_i v_i^T (thin SVD), rho_j = |column j of J|, for sigma_i above
/// the tolerance: alpha_i = u_i^T x-dot, M_i = (1/sigma_i) sum_j |v_ji| rho_j,
/// gamma_i = gamma_max min(1, 1/M_i), phi_i = clamp((alpha_i/sigma_i) v_i, gamma_i), and
/// q-dot = clamp(sum_i phi_i, gamma_max), clamp(w, d) scaling w down to max_j |w_j| = d.
///
/// Each direction is damped by how much joint motion it asks for, not by one lambda, so the
/// well-conditioned directions stay exact while one near a singularity is held to gamma_i.
/// max_j |q-dot_j| <= gamma_max always; J q-dot = x-dot only when nothing is clamped.
class SelectivelyDampedSolver {
 public:
  explicit SelectivelyDampedSolver(SelectivelyDampedOptions options = {});

  const SelectivelyDampedOptions& options() const { return options_; }
  /// Throws std::invalid_argument unless gamma_max is finite and > 0.
  void setOptions(const SelectivelyDampedOptions& options);

  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             SelectivelyDampedResult& result);

 private:
  SelectivelyDampedOptions options_;
  SvdInverse svd_;
  Eigen::VectorXd columnNorms_;
  Eigen::VectorXd share_;
};

}  // namespace redlab
