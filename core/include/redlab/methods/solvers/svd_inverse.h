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
///
/// A single row is factored exactly (sigma = |a|, v = a / sigma). Two rows (every planar
/// position task) take the closed-form eigen-decomposition of the 2 x 2 matrix A A^T with
/// v_i = A^T u_i / sigma_i when sigma_min >= kClosedFormConditionLimit sigma_max, where that
/// form loses at most about 1e-12 relative to the SVD (its error grows as the square of
/// sigma_max / sigma_min: with a limit of 1e-3 it reached 1e-8 in J A^+ x - x); other matrices,
/// and two rows nearer to rank loss, use Eigen's JacobiSVD.
class SvdInverse {
 public:
  /// Factors `matrix` (thin U and V). A negative `tolerance` selects defaultRankTolerance().
  void compute(const Eigen::MatrixXd& matrix, double tolerance = -1.0);

  int rank() const { return rank_; }
  double tolerance() const { return tolerance_; }
  const Eigen::VectorXd& singularValues() const { return sigma_; }
  const Eigen::MatrixXd& u() const { return u_; }
  const Eigen::MatrixXd& v() const { return v_; }

  /// out = A_lambda b (lambda = 0: A^+ b).
  void apply(const Eigen::VectorXd& b, double lambda, Eigen::VectorXd& out) const;
  /// out = A_lambda as a matrix (lambda = 0: A^+).
  void inverse(double lambda, Eigen::MatrixXd& out) const;
  /// out = I - A^+ A, the projector onto the null space of A (undamped).
  void nullProjector(Eigen::MatrixXd& out) const;
  /// w -= A^+ A w: w projected onto the null space of A without forming the n x n projector.
  void projectOntoNullSpace(Eigen::VectorXd& w) const;
  /// rows -= (rows A^+) A: each row of `rows` projected onto the null space of A (B P).
  void projectRows(Eigen::MatrixXd& rows) const;

  /// sigma_min / sigma_max above which two rows are factored in closed form.
  static constexpr double kClosedFormConditionLimit = 1e-2;

 private:
  // The factor that multiplies v_i u_i^T: 1 / sigma_i, or the damped one.
  double gain(int i, double lambda) const;
  // The 2 x 2 closed form; false when A is too near rank loss for it.
  bool computeTwoRows(const Eigen::MatrixXd& matrix);
  // The directions the inverse keeps: all with damping, the first `rank` without.
  int directions(double lambda) const {
    return lambda > 0.0 ? static_cast<int>(sigma_.size()) : rank_;
  }

  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd sigma_;
  Eigen::MatrixXd u_;
  Eigen::MatrixXd v_;
  int rank_{0};
  double tolerance_{0.0};
  int rows_{0};
  int cols_{0};
};

}  // namespace redlab
