#include "redlab/solvers/svd_inverse.h"

#include "redlab/jacobian_analysis.h"

namespace redlab {

void SvdInverse::compute(const Eigen::MatrixXd& matrix, double tolerance) {
  rows_ = static_cast<int>(matrix.rows());
  cols_ = static_cast<int>(matrix.cols());
  svd_.compute(matrix, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd_.singularValues();
  tolerance_ = tolerance < 0.0 ? defaultRankTolerance(sigma, rows_, cols_) : tolerance;
  rank_ = 0;
  for (int i = 0; i < sigma.size(); ++i)
    if (sigma[i] > tolerance_)
      ++rank_;
}

double SvdInverse::gain(int i, double lambda) const {
  const double sigma = svd_.singularValues()[i];
  if (lambda > 0.0)
    return sigma / (sigma * sigma + lambda * lambda);
  return i < rank_ ? 1.0 / sigma : 0.0;
}

void SvdInverse::apply(const Eigen::VectorXd& b, double lambda, Eigen::VectorXd& out) const {
  out.setZero(cols_);
  // Damping keeps every direction (each with a finite gain); A^+ drops the ones at rank < min.
  const int count = lambda > 0.0 ? static_cast<int>(svd_.singularValues().size()) : rank_;
  for (int i = 0; i < count; ++i) {
    const double along = svd_.matrixU().col(i).dot(b);
    // Undamped, the division is the one the `pinv` solver performs, so both agree to the bit.
    const double coefficient =
        lambda > 0.0 ? gain(i, lambda) * along : along / svd_.singularValues()[i];
    out += svd_.matrixV().col(i) * coefficient;
  }
}

void SvdInverse::inverse(double lambda, Eigen::MatrixXd& out) const {
  out.setZero(cols_, rows_);
  const int count = lambda > 0.0 ? static_cast<int>(svd_.singularValues().size()) : rank_;
  for (int i = 0; i < count; ++i)
    out.noalias() += gain(i, lambda) * svd_.matrixV().col(i) * svd_.matrixU().col(i).transpose();
}

void SvdInverse::nullProjector(Eigen::MatrixXd& out) const {
  // I - A^+ A = I - sum_{i < rank} v_i v_i^T.
  out.setIdentity(cols_, cols_);
  for (int i = 0; i < rank_; ++i)
    out.noalias() -= svd_.matrixV().col(i) * svd_.matrixV().col(i).transpose();
}

}  // namespace redlab
