#pragma once
/// \file
/// The SVD inverses the methods beyond chapter 2 share: A^+ and the damped A_lambda.

#include <Eigen/Core>
#include <Eigen/SVD>

namespace redlab {

/// Factors a matrix A once and applies A^+ (with the rank tolerance of the `pinv` method) or
/// the damped inverse A_lambda = A^T (A A^T + lambda^2 I)^-1 = sum_i sigma_i / (sigma_i^2 +
/// lambda^2) v_i u_i^T. Lambda = 0 is A^+ itself: the damped form would divide by zero.
/// Keeps its workspace, so repeated solves of one size do not allocate.
class SvdInverse {
 public:
  /// Factors `matrix` (thin U and V). A negative `tolerance` selects defaultRankTolerance().
  void compute(const Eigen::MatrixXd& matrix, double tolerance = -1.0);

  int rank() const { return rank_; }
  double tolerance() const { return tolerance_; }
  const Eigen::VectorXd& singularValues() const { return svd_.singularValues(); }
  const Eigen::MatrixXd& u() const { return svd_.matrixU(); }
  const Eigen::MatrixXd& v() const { return svd_.matrixV(); }

  /// out = A_lambda b (lambda = 0: A^+ b).
  void apply(const Eigen::VectorXd& b, double lambda, Eigen::VectorXd& out) const;
  /// out = A_lambda as a matrix (lambda = 0: A^+).
  void inverse(double lambda, Eigen::MatrixXd& out) const;
  /// out = I - A^+ A, the projector onto the null space of A (undamped).
  void nullProjector(Eigen::MatrixXd& out) const;

 private:
  // The factor that multiplies v_i u_i^T: 1 / sigma_i, or the damped one.
  double gain(int i, double lambda) const;

  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  int rank_{0};
  double tolerance_{0.0};
  int rows_{0};
  int cols_{0};
};

}  // namespace redlab
