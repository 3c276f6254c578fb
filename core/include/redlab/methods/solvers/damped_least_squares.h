#pragma once
/// \file
/// Damped least squares, the singularity-avoidance method (Eq. 2.43-2.48).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// Options of DampedLeastSquaresSolver.
struct DampedLeastSquaresOptions {
  double lambda{0.1};                 ///< Damping factor lambda >= 0 of Eq. 2.44.
  bool computeSingularValues{false};  ///< Also compute the singular values and rank of J_e.
  bool keepMatrices{false};           ///< Also store the damped inverse (Eq. 2.96) in the result.
};

/// Result of DampedLeastSquaresSolver.
struct DampedLeastSquaresResult : VelocitySolution {
  Eigen::MatrixXd dampedInverse{};  ///< (J^T J + lambda^2 I)^-1 J^T (n x m), with keepMatrices.
};

/// q-dot_lambda = (J^T J + lambda^2 I)^-1 J^T x-dot (Eq. 2.47).
///
/// The solver evaluates the identical expression J^T (J J^T + lambda^2 I)^-1 x-dot, which
/// factors an m x m matrix instead of an n x n one; both sides are equal for every lambda > 0.
/// With lambda > 0 it never fails; with lambda = 0 it becomes Eq. 2.18 and reports
/// SolveStatus::SingularMatrix at a singular posture.
class DampedLeastSquaresSolver {
 public:
  explicit DampedLeastSquaresSolver(DampedLeastSquaresOptions options = {});

  const DampedLeastSquaresOptions& options() const { return options_; }
  /// Throws std::invalid_argument for a negative or non-finite lambda.
  void setOptions(const DampedLeastSquaresOptions& options);

  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             DampedLeastSquaresResult& result);
  DampedLeastSquaresResult solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate);

 private:
  // m other than 2 or 3, with dynamic-size workspace; false when the matrix is singular.
  bool solveGeneral(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                    DampedLeastSquaresResult& result);

  DampedLeastSquaresOptions options_;
  Eigen::MatrixXd gram_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd multiplier_;
  Eigen::MatrixXd gramInverse_;              // only for keepMatrices
  Eigen::MatrixXd conditionWorkspace_;       // only for lambda = 0
  Eigen::JacobiSVD<Eigen::MatrixXd> probe_;  // only for computeSingularValues
};

}  // namespace redlab
