#pragma once
// Fixed-size kernels for the m x m systems of a planar task (m = 2 or 3) and the few-row
// systems of configuration control; internal to the core library. For these sizes Eigen's
// dynamic-size products and factorisations spend most of their time dispatching.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "methods/solvers/condition_estimate.h"

namespace redlab::detail {

/// Fixed-size view of a J whose row count M is known: Eigen then unrolls the small dimension
/// instead of dispatching to its general matrix kernels, which dominate for m = 2 or 3.
template <int M>
using FixedRowsMap = Eigen::Map<const Eigen::Matrix<double, M, Eigen::Dynamic>>;

/// J J^T + shift I for a J of M rows, built in one pass over the columns.
template <int M>
Eigen::Matrix<double, M, M> shiftedRowGram(const Eigen::MatrixXd& jacobian, double shift) {
  Eigen::Matrix<double, M, M> gram = Eigen::Matrix<double, M, M>::Zero();
  const FixedRowsMap<M> rows(jacobian.data(), M, jacobian.cols());
  for (Eigen::Index k = 0; k < rows.cols(); ++k)
    gram.noalias() += rows.col(k) * rows.col(k).transpose();
  gram.diagonal().array() += shift;
  return gram;
}

/// Cholesky factorisation G = L L^T of a small symmetric positive definite M x M matrix,
/// fully unrolled. It keeps the reciprocal of every pivot, so a solve multiplies where Eigen's
/// LLT divides: for m = 2 or 3 the chain of dependent divisions was most of a solve's time.
/// Reads the lower triangle of G only, like Eigen's LLT.
template <int M>
class SmallCholesky {
 public:
  using Vector = Eigen::Matrix<double, M, 1>;
  using Square = Eigen::Matrix<double, M, M>;

  /// False when a pivot is not positive (or is NaN): G is not positive definite.
  bool compute(const Square& gram) {
    for (int j = 0; j < M; ++j) {
      double pivot = gram(j, j);
      for (int k = 0; k < j; ++k)
        pivot -= factor_(j, k) * factor_(j, k);
      if (!(pivot > 0.0))
        return false;
      const double diagonal = std::sqrt(pivot);
      factor_(j, j) = diagonal;
      reciprocal_[j] = 1.0 / diagonal;
      for (int i = j + 1; i < M; ++i) {
        double sum = gram(i, j);
        for (int k = 0; k < j; ++k)
          sum -= factor_(i, k) * factor_(j, k);
        factor_(i, j) = sum * reciprocal_[j];
      }
    }
    return true;
  }

  /// G^-1 b for any M-entry vector expression b.
  template <typename Rhs>
  Vector solve(const Rhs& b) const {
    Vector y;
    for (int i = 0; i < M; ++i) {
      double sum = b[i];
      for (int k = 0; k < i; ++k)
        sum -= factor_(i, k) * y[k];
      y[i] = sum * reciprocal_[i];
    }
    for (int i = M - 1; i >= 0; --i) {
      double sum = y[i];
      for (int k = i + 1; k < M; ++k)
        sum -= factor_(k, i) * y[k];
      y[i] = sum * reciprocal_[i];
    }
    return y;
  }

  Square inverse() const {
    Square result;
    for (int j = 0; j < M; ++j)
      result.col(j) = solve(Vector::Unit(j));
    return result;
  }

 private:
  Square factor_;
  Vector reciprocal_;
};

/// Inverse of a symmetric positive definite 2 x 2 matrix (lower triangle read) from its
/// adjugate: one division where a Cholesky solve takes two square roots and two divisions in
/// a row. For 2 x 2 systems this (Cramer's rule) is forward stable, so it is as accurate as the
/// matrix's conditioning allows. False unless the matrix is positive definite.
inline bool invertSpd2x2(const Eigen::Matrix2d& gram, Eigen::Matrix2d& inverse) {
  const double offDiagonal = gram(1, 0);
  const double determinant = gram(0, 0) * gram(1, 1) - offDiagonal * offDiagonal;
  if (!(gram(0, 0) > 0.0) || !(determinant > 0.0))
    return false;
  const double scale = 1.0 / determinant;
  inverse(0, 0) = gram(1, 1) * scale;
  inverse(1, 1) = gram(0, 0) * scale;
  inverse(0, 1) = inverse(1, 0) = -offDiagonal * scale;
  return true;
}

/// A J of two rows viewed with N columns known at compile time (N = 3: the book's arms) or
/// Eigen::Dynamic. With N fixed Eigen unrolls every product over the columns as well.
template <int N>
using TwoRowMap = Eigen::Map<const Eigen::Matrix<double, 2, N>>;

/// The entries a = |r1|^2, b = r1 . r2, c = |r2|^2 of G = J J^T for a J of two rows r1, r2,
/// in one pass over the columns (a compile-time count for a fixed N).
template <int N>
void twoRowGram(const TwoRowMap<N>& rows, double& a, double& b, double& c) {
  for (Eigen::Index j = 0; j < rows.cols(); ++j) {
    a += rows(0, j) * rows(0, j);
    b += rows(0, j) * rows(1, j);
    c += rows(1, j) * rows(1, j);
  }
}

/// det G = a c - b^2 of G = J J^T for a J of two rows r1, r2, with a = |r1|^2, b = r1 . r2,
/// c = |r2|^2. Formed directly it cancels as the rows turn parallel, so it is taken directly only
/// where the cancellation is bounded: det >= a c / 16 keeps its relative rounding within 32 n
/// epsilon (b carries n epsilon sqrt(a c) from its sum), the same order as the second pass below.
/// Nearer a singularity it is a |r2 - (b / a) r1|^2, which keeps the accuracy of an SVD however
/// close the rows come: that costs a second pass over the columns, which a trajectory away from
/// singularities never pays. `scales` (n entries > 0, or null) weights the columns as in
/// J D^2 J^T, when a, b and c were formed with the same weights.
template <int N>
double twoRowGramDeterminant(const TwoRowMap<N>& rows, double a, double b, double c,
                             const double* scales = nullptr) {
  const double product = a * c;
  const double direct = product - b * b;
  if (direct >= 0.0625 * product && product <= std::numeric_limits<double>::max())
    return direct;
  if (!(a > 0.0))
    return 0.0;
  const double ratio = b / a;
  // A plain loop: a fixed N unrolls it, and for a handful of dynamic columns Eigen's
  // reductions cost more than the arithmetic.
  double residual = 0.0;
  for (Eigen::Index j = 0; j < rows.cols(); ++j) {
    const double d = rows(1, j) - ratio * rows(0, j);
    residual += scales ? d * d * scales[j] : d * d;
  }
  return a * residual;
}

/// sigma_max^2 of G = [a b; b c]: (a + c) / 2 + |((a - c) / 2, b)|, two non-negative terms.
inline double twoRowLargestSquared(double a, double b, double c) {
  const double half = 0.5 * (a - c);
  // No hypot: glibc's is slow here, and |J| stays far below the overflow of its squares.
  return 0.5 * (a + c) + std::sqrt(half * half + b * b);
}

/// Singular values sigma_max >= sigma_min of a J with two rows and at least two columns, in
/// closed form from a, b, c (see twoRowGramDeterminant()): sigma_min^2 = det G / sigma_max^2,
/// which keeps the accuracy of an SVD also near rank loss because det G does. At these sizes
/// JacobiSVD spends most of its time in its QR preconditioner, and a trajectory asks for the
/// values at every step.
template <int N>
void twoRowSingularValues(const TwoRowMap<N>& rows, double a, double b, double c, double& largest,
                          double& smallest) {
  const double largestSquared = twoRowLargestSquared(a, b, c);
  const double determinant = twoRowGramDeterminant(rows, a, b, c);
  largest = std::sqrt(largestSquared);
  smallest = largestSquared > 0.0 ? std::sqrt(determinant / largestSquared) : 0.0;
}

/// Rank of a J with two rows and `cols` columns from its two singular values, with the
/// default tolerance max(m, n) sigma_max eps (defaultRankTolerance()), inline: a run counts it
/// at every step.
inline int twoRowRank(double largest, double smallest, Eigen::Index cols) {
  const double tolerance = static_cast<double>(std::max<Eigen::Index>(2, cols)) * largest *
                           std::numeric_limits<double>::epsilon();
  return (largest > tolerance ? 1 : 0) + (smallest > tolerance ? 1 : 0);
}

/// Estimated 1 / cond_1(G) of a small matrix factored by `cholesky`.
template <int M>
double reciprocalCondition(Eigen::MatrixXd& workspace, const Eigen::Matrix<double, M, M>& gram,
                           const SmallCholesky<M>& cholesky) {
  const auto solve = [&cholesky](const auto& b, auto& x) { x = cholesky.solve(b); };
  return reciprocalCondition(workspace, lowerSymmetricL1Norm(gram), M, solve, solve);
}

}  // namespace redlab::detail
