#include "redlab/methods/solvers/svd_inverse.h"

#include <algorithm>
#include <cmath>

#include "redlab/kinematics/jacobian_analysis.h"

namespace redlab {

bool SvdInverse::computeTwoRows(const Eigen::MatrixXd& matrix) {
  // A A^T = [a b; b c]: eigenvalues mean +- radius, the smaller one from the determinant so
  // that it keeps its relative accuracy.
  const double a = matrix.row(0).squaredNorm();
  const double b = matrix.row(0).dot(matrix.row(1));
  const double c = matrix.row(1).squaredNorm();
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  const double large = mean + radius;
  if (!(large > 0.0))
    return false;
  const double small = std::max(0.0, (a * c - b * b) / large);
  if (small < kClosedFormConditionLimit * kClosedFormConditionLimit * large)
    return false;
  // The eigenvector of `large` from whichever row of (A A^T - large I) is longer.
  Eigen::Vector2d first(b, large - a);
  const Eigen::Vector2d other(large - c, b);
  if (other.squaredNorm() > first.squaredNorm())
    first = other;
  if (first.squaredNorm() == 0.0)
    first = a >= c ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
  first.normalize();
  sigma_.resize(2);
  sigma_ << std::sqrt(large), std::sqrt(small);
  u_.resize(2, 2);
  u_.col(0) = first;
  u_.col(1) = Eigen::Vector2d(-first[1], first[0]);
  v_.resize(cols_, 2);
  for (int i = 0; i < 2; ++i) {
    // In two steps, so that no temporary vector is allocated.
    v_.col(i).noalias() = matrix.transpose() * u_.col(i);
    v_.col(i) /= sigma_[i];
  }
  return true;
}

void SvdInverse::compute(const Eigen::MatrixXd& matrix, double tolerance) {
  rows_ = static_cast<int>(matrix.rows());
  cols_ = static_cast<int>(matrix.cols());
  if (rows_ == 1 && cols_ > 0) {
    // One row a: sigma = |a|, u = 1, v = a^T / |a| (any unit v when a = 0).
    const double norm = matrix.row(0).norm();
    sigma_.setConstant(1, norm);
    u_.setOnes(1, 1);
    v_.setZero(cols_, 1);
    if (norm > 0.0)
      v_.col(0) = matrix.row(0).transpose() / norm;
    else
      v_(0, 0) = 1.0;
  } else if (!(rows_ == 2 && cols_ >= 2 && computeTwoRows(matrix))) {
    svd_.compute(matrix, Eigen::ComputeThinU | Eigen::ComputeThinV);
    sigma_ = svd_.singularValues();
    u_ = svd_.matrixU();
    v_ = svd_.matrixV();
  }
  tolerance_ = tolerance < 0.0 ? defaultRankTolerance(sigma_, rows_, cols_) : tolerance;
  rank_ = 0;
  for (int i = 0; i < sigma_.size(); ++i)
    if (sigma_[i] > tolerance_)
      ++rank_;
}

double SvdInverse::gain(int i, double lambda) const {
  const double sigma = sigma_[i];
  if (lambda > 0.0)
    return sigma / (sigma * sigma + lambda * lambda);
  return i < rank_ ? 1.0 / sigma : 0.0;
}

void SvdInverse::apply(const Eigen::VectorXd& b, double lambda, Eigen::VectorXd& out) const {
  out.setZero(cols_);
  for (int i = 0; i < directions(lambda); ++i) {
    const double along = u_.col(i).dot(b);
    // Undamped, the division is the one the `pinv` solver performs.
    const double coefficient = lambda > 0.0 ? gain(i, lambda) * along : along / sigma_[i];
    out += v_.col(i) * coefficient;
  }
}

void SvdInverse::inverse(double lambda, Eigen::MatrixXd& out) const {
  out.setZero(cols_, rows_);
  for (int i = 0; i < directions(lambda); ++i)
    out.noalias() += gain(i, lambda) * v_.col(i) * u_.col(i).transpose();
}

void SvdInverse::nullProjector(Eigen::MatrixXd& out) const {
  // I - A^+ A = I - sum_{i < rank} v_i v_i^T.
  out.setIdentity(cols_, cols_);
  for (int i = 0; i < rank_; ++i)
    out.noalias() -= v_.col(i) * v_.col(i).transpose();
}

void SvdInverse::projectOntoNullSpace(Eigen::VectorXd& w) const {
  for (int i = 0; i < rank_; ++i)
    w -= v_.col(i) * v_.col(i).dot(w);
}

void SvdInverse::projectRows(Eigen::MatrixXd& rows) const {
  for (int i = 0; i < rank_; ++i)
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
      rows.row(r) -= rows.row(r).dot(v_.col(i)) * v_.col(i).transpose();
}

}  // namespace redlab
