#pragma once
/// \file
/// The full-row-rank pseudo-inverse J^+ = J^T (J J^T)^-1 (Eq. 2.18, 2.23).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// Options of RowRankPseudoInverseSolver.
struct RowRankOptions {
  /// J J^T counts as singular when its reciprocal condition number estimate is below this.
  double reciprocalConditionLimit{1e-12};
  /// Also compute the singular values and rank of J_e (costs an SVD).
  bool computeSingularValues{false};
  /// Also store J^+ (n x m) in the result.
  bool keepMatrices{false};
};

/// Result of RowRankPseudoInverseSolver.
struct RowRankResult : VelocitySolution {
  Eigen::MatrixXd pseudoInverse{};  ///< J^T (J J^T)^-1, with keepMatrices and status Ok.
  double reciprocalCondition{0.0};  ///< Estimate for J J^T; 0 when the factorisation failed.
};

/// q-dot = J^T (J J^T)^-1 x-dot. Only valid while J has full row rank; at a singular posture
/// (Example 2.2 b) J J^T has no inverse and the solver reports SolveStatus::SingularMatrix with
/// zero rates instead of returning NaN or huge numbers.
class RowRankPseudoInverseSolver {
 public:
  explicit RowRankPseudoInverseSolver(RowRankOptions options = {});

  const RowRankOptions& options() const { return options_; }
  void setOptions(const RowRankOptions& options) { options_ = options; }

  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             RowRankResult& result);
  RowRankResult solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate);

 private:
  // m other than 2 or 3, with dynamic-size workspace; false when J J^T is singular.
  bool solveGeneral(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                    RowRankResult& result);

  RowRankOptions options_;
  Eigen::MatrixXd gram_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd multiplier_;
  Eigen::MatrixXd gramInverse_;  // only for keepMatrices
  Eigen::MatrixXd conditionWorkspace_;
  Eigen::JacobiSVD<Eigen::MatrixXd> probe_;  // only for computeSingularValues
};

}  // namespace redlab
