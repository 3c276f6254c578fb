#pragma once
/// \file
/// Exact solution by the Moore-Penrose pseudo-inverse computed with the SVD (Eq. 2.15-2.17).

#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// Options of PseudoInverseSolver.
struct PseudoInverseOptions {
  /// Singular values at or below this count as zero (m' in Eq. 2.17). A negative value selects
  /// defaultRankTolerance(): max(m, n) * sigma_max * epsilon, as MATLAB's pinv does.
  double rankTolerance{-1.0};
  /// Also store J^+ and the full SVD factors u, v (Eq. 2.27-2.31) in the result.
  bool keepMatrices{false};
};

/// Result of PseudoInverseSolver. Singular values and rank are always filled.
struct PseudoInverseResult : VelocitySolution {
  Eigen::MatrixXd pseudoInverse{};  ///< J^+ (n x m), with keepMatrices.
  Eigen::MatrixXd u{};              ///< m x m, with keepMatrices.
  Eigen::MatrixXd v{};              ///< n x n, with keepMatrices.
  double tolerance{0.0};            ///< The rank tolerance used.
};

/// q-dot_p = J^+ x-dot (Eq. 2.15) with J^+ = sum_{i<=m'} v_i u_i^T / sigma_i (Eq. 2.17).
///
/// Works at any rank: at a singular posture the directions with sigma_i = 0 are dropped, which
/// is Example 2.2 (b). Near a singularity the rates grow like 1/sigma_min; that is the method.
/// The solver keeps its SVD workspace, so repeated solves of one size do not allocate.
class PseudoInverseSolver {
 public:
  explicit PseudoInverseSolver(PseudoInverseOptions options = {});

  const PseudoInverseOptions& options() const { return options_; }
  void setOptions(const PseudoInverseOptions& options);

  /// Solves J q-dot = x-dot; throws std::invalid_argument when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             PseudoInverseResult& result);
  PseudoInverseResult solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate);

 private:
  PseudoInverseOptions options_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
};

}  // namespace redlab
