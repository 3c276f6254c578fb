#pragma once
/// \file
/// Rank, singular values, range and null space of a Jacobian (Eq. 2.3-2.5, 2.16-2.17).

#include <Eigen/Core>

namespace redlab {

/// The rank tolerance used when none is given: max(m, n) * sigma_max * machine epsilon, the
/// convention of MATLAB's rank() and pinv(). Singular values at or below it count as zero.
double defaultRankTolerance(const Eigen::VectorXd& singularValues, int rows, int cols);

/// Everything the SVD J = U Sigma V^T tells about a Jacobian.
struct JacobianAnalysis {
  Eigen::VectorXd singularValues{};  ///< sigma_1 >= ... >= sigma_min(m,n) >= 0.
  Eigen::MatrixXd u{};               ///< m x m left singular vectors (Eq. 2.27).
  Eigen::MatrixXd v{};               ///< n x n right singular vectors (Eq. 2.28).
  int rank{0};                       ///< m' in Eq. 2.17: singular values above the tolerance.
  double tolerance{0.0};             ///< The tolerance the rank was counted with.
  Eigen::MatrixXd rangeBasis{};      ///< m x m' orthonormal basis of R(J) (Eq. 2.3).
  Eigen::MatrixXd nullSpaceBasis{};  ///< n x (n - m') orthonormal basis of N(J) (Eq. 2.4).
  double conditionNumber{0.0};       ///< sigma_max / sigma_min(m,n); infinity when singular.
  double manipulability{0.0};        ///< Product of the min(m, n) singular values.
};

/// Full SVD analysis of `jacobian`. A negative `tolerance` selects defaultRankTolerance().
JacobianAnalysis analyzeJacobian(const Eigen::MatrixXd& jacobian, double tolerance = -1.0);

/// The pseudo-inverse V Sigma* U^T of Eq. 2.16, from an analysis of the same matrix.
Eigen::MatrixXd pseudoInverseFromAnalysis(const JacobianAnalysis& analysis);

/// The two singular-value maps of Eq. 2.48 for one sigma: exact 1/sigma, damped
/// sigma/(sigma^2+l^2).
struct SingularValueMap {
  double exact{0.0};   ///< 1/sigma; +infinity for sigma = 0.
  double damped{0.0};  ///< sigma / (sigma^2 + lambda^2); 0 for sigma = lambda = 0.
};

/// Evaluates Eq. 2.48 at `sigma` for damping `lambda` (both >= 0).
SingularValueMap singularValueMap(double sigma, double lambda);

/// Peak of the damped map sigma/(sigma^2+lambda^2): it lies at sigma = lambda with value
/// 1/(2 lambda), which bounds the joint-rate gain of damped least squares.
double dampedGainBound(double lambda);

}  // namespace redlab
