#pragma once
// The pseudo-inverse and the damped inverse of a J with two rows (every planar position task)
// in closed form, for the methods beyond chapter 2; internal to the core library. SvdInverse
// gives the same inverses for any matrix, but for m = 2 its dynamic-size factors and the n x 2
// matrix V cost several times the arithmetic the methods need.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "methods/solvers/small_systems.h"
#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab::detail {

/// J = U diag(sigma) V^T for a J of two rows and at least two columns, from the closed-form
/// eigen-decomposition of G = J J^T, without forming V (and U only on request). Since v_i = J^T u_i
/// / sigma_i, every inverse of the methods is J^T times a 2 x 2 matrix: A_lambda = J^T U diag(g)
/// U^T with g_i = 1 / (sigma_i^2 + lambda^2), and A^+ the same with g_i = 1 / sigma_i^2 over the
/// directions above the rank tolerance (0 for the others). The sum over the two directions is
/// the one SvdInverse::apply() forms, grouped differently, so it agrees with it to rounding.
///
/// The singular values come from det G and sigma_max^2 as in twoRowSingularValues(), accurate
/// to rounding also near rank loss. A J that keeps both directions although sigma_min <
/// kConditionLimit sigma_max is declined, and the caller takes its SVD path: the rounding of J^T (U
/// diag(g) U^T x) grows as (sigma_max / sigma_min)^2 (2e-12 at the limit, measured as J q-dot -
/// x-dot), and below the limit the answers stay those of SvdInverse exactly. A dropped direction
/// (sigma_2 at or below the tolerance, e.g. Example 2.2 (b)) is fine: u_1 is then determined to
/// rounding.
template <int N>
class TwoRowInverse {
 public:
  using Rows = TwoRowMap<N>;

  /// sigma_min / sigma_max below which a J of rank 2 is declined: SvdInverse's own limit.
  static constexpr double kConditionLimit = SvdInverse::kClosedFormConditionLimit;

  /// Factors J (viewed by `rows`); a negative `tolerance` selects the default one,
  /// max(m, n) sigma_max epsilon. False when J is declined (see above) or its squared entries
  /// are not finite, in which case nothing of the factor may be used.
  bool factor(const Rows& rows, double tolerance) {
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
    twoRowGram(rows, a, b, c);
    return factorGram(rows, a, b, c, tolerance);
  }

  /// Factors J D for the diagonal D = diag(sqrt(scales_j)) without forming it or a square
  /// root: G = J D^2 J^T sums the columns weighted by `scales` (n entries > 0).
  bool factorScaled(const Rows& rows, const double* scales, double tolerance) {
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
    for (Eigen::Index j = 0; j < rows.cols(); ++j) {
      a += rows(0, j) * rows(0, j) * scales[j];
      b += rows(0, j) * rows(1, j) * scales[j];
      c += rows(1, j) * rows(1, j) * scales[j];
    }
    return factorGram(rows, a, b, c, tolerance, scales);
  }

  /// Factors J from G = [a b; b c], which the caller formed (with `scales` as in factorScaled(),
  /// or null), in the same pass as its own sums over the columns.
  bool factorGram(const Rows& rows, double a, double b, double c, double tolerance,
                  const double* scales = nullptr) {
    // A NaN or infinity anywhere in J reaches a or c (b may then be NaN too).
    if (!std::isfinite(a + c))
      return false;
    a_ = a;
    b_ = b;
    c_ = c;
    largestSquared_ = twoRowLargestSquared(a, b, c);
    determinant_ = twoRowGramDeterminant(rows, a, b, c, scales);
    sigma_[0] = std::sqrt(largestSquared_);
    sigma_[1] = largestSquared_ > 0.0 ? std::sqrt(determinant_ / largestSquared_) : 0.0;
    const double relativeTolerance = static_cast<double>(std::max<Eigen::Index>(2, rows.cols())) *
                                     std::numeric_limits<double>::epsilon();
    tolerance_ = tolerance >= 0.0 ? tolerance : relativeTolerance * sigma_[0];
    // The decisions compare squares (sigma_2^2 = det G / sigma_1^2), so that none waits for the
    // square roots above, which only the report reads.
    const double squaredTolerance = tolerance >= 0.0
                                        ? tolerance * tolerance
                                        : relativeTolerance * relativeTolerance * largestSquared_;
    const bool keepsFirst = largestSquared_ > squaredTolerance;
    const bool keepsSecond = determinant_ > squaredTolerance * largestSquared_;
    rank_ = (keepsFirst ? 1 : 0) + (keepsSecond ? 1 : 0);
    return !(keepsSecond &&
             determinant_ < kConditionLimit * kConditionLimit * largestSquared_ * largestSquared_);
  }

  double largest() const { return sigma_[0]; }
  double smallest() const { return sigma_[1]; }
  int rank() const { return rank_; }
  double tolerance() const { return tolerance_; }
  /// The left singular vectors u_1, u_2 as columns, formed on request: the inverses need them
  /// only where J has lost rank.
  Eigen::Matrix2d leftVectors() const {
    // The eigenvector of the larger eigenvalue from whichever row of G - sigma_max^2 I is
    // longer, so that neither cancels; any unit vector when G is a multiple of I.
    const double large = largestSquared_;
    Eigen::Vector2d first(b_, large - a_);
    const Eigen::Vector2d other(large - c_, b_);
    if (other.squaredNorm() > first.squaredNorm())
      first = other;
    const double length = first.norm();
    if (length > 0.0)
      first /= length;
    else
      first = a_ >= c_ ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
    Eigen::Matrix2d u;
    u << first[0], -first[1], first[1], first[0];
    return u;
  }

  /// U diag(g) U^T, so that A_lambda b = J^T (U diag(g) U^T b): lambda > 0 damps both
  /// directions, lambda = 0 keeps those above the tolerance (the pseudo-inverse). Where both
  /// directions count it is (G + lambda^2 I)^-1, formed from the adjugate and the determinant
  /// (sigma_1^2 + lambda^2)(sigma_2^2 + lambda^2), a product without cancellation: no
  /// eigenvectors and one division.
  Eigen::Matrix2d inverseGram(double lambda) const {
    if (!(lambda > 0.0 || rank_ == 2))
      return rankDeficientInverseGram();
    // (sigma_1^2 + l^2)(sigma_2^2 + l^2) = det G + l^2 (trace G + l^2): sums of non-negative
    // terms, and no square root on the way from J to q-dot.
    const double shift = lambda * lambda;
    const double scale = 1.0 / (determinant_ + shift * (a_ + c_ + shift));
    Eigen::Matrix2d result;
    result << (c_ + shift) * scale, -b_ * scale, -b_ * scale, (a_ + shift) * scale;
    return result;
  }

  /// Singular values, rank and metSingularity of J into `result`, as factorForResult() does.
  void report(VelocitySolution& result) const {
    result.singularValues.resize(2);
    result.singularValues[0] = sigma_[0];
    result.singularValues[1] = sigma_[1];
    result.rank = rank_;
    result.metSingularity = rank_ < 2;
  }

 private:
  // inverseGram() for lambda = 0 and rank 1 or 0: u_1 u_1^T / sigma_1^2, or 0. Apart, so that
  // the common case stays small enough to be inlined.
  Eigen::Matrix2d rankDeficientInverseGram() const {
    if (rank_ == 0)
      return Eigen::Matrix2d::Zero();
    const Eigen::Vector2d first = leftVectors().col(0);
    return first * first.transpose() / largestSquared_;
  }

  double a_{0.0};  // G = [a b; b c]
  double b_{0.0};
  double c_{0.0};
  double largestSquared_{0.0};  // sigma_1^2
  double determinant_{0.0};     // det G = sigma_1^2 sigma_2^2
  double sigma_[2]{0.0, 0.0};
  int rank_{0};
  double tolerance_{0.0};
};

/// A vector of n entries viewed with N known at compile time (or Eigen::Dynamic), so that the
/// fast paths write into result storage without a temporary.
template <int N>
using FixedVectorMap = Eigen::Map<Eigen::Matrix<double, N, 1>>;

/// Row `row` of J_c as an n-vector in place (a stride of k entries between columns), so that
/// the fast paths need no copy of the active row.
template <int N>
using TaskRowMap = Eigen::Map<const Eigen::Matrix<double, N, 1>, 0, Eigen::InnerStride<>>;

template <int N>
TaskRowMap<N> taskRow(const TaskBlock& extra, int row) {
  return TaskRowMap<N>(extra.jacobian.data() + row, extra.jacobian.cols(),
                       Eigen::InnerStride<>(extra.jacobian.rows()));
}

/// e = J q-dot - x-dot for a J of two rows, with q-dot already in result.jointRates.
template <int N>
void twoRowTaskError(const TwoRowMap<N>& rows, const Eigen::VectorXd& taskRate,
                     VelocitySolution& result) {
  const Eigen::Map<const Eigen::Matrix<double, N, 1>> rates(result.jointRates.data(), rows.cols());
  result.taskError.resize(2);
  Eigen::Map<Eigen::Vector2d>(result.taskError.data()) =
      rows * rates - Eigen::Vector2d(taskRate[0], taskRate[1]);
}

/// Both task-priority fast paths without a secondary row: q-dot = J^T (U diag(g) U^T x-dot),
/// the pseudo-inverse (lambda = 0) or the damped inverse, also into `particularRate`, reported
/// and with its task error. False when J is declined or x-dot is not finite; then nothing in
/// `result` may be used.
template <int N>
bool solveMainTaskTwoRows(const TwoRowMap<N>& rows, const Eigen::VectorXd& taskRate,
                          double tolerance, double lambda, Eigen::VectorXd& particularRate,
                          VelocitySolution& result) {
  TwoRowInverse<N> main;
  if (!std::isfinite(taskRate[0] + taskRate[1]) || !main.factor(rows, tolerance))
    return false;
  main.report(result);
  const Eigen::Index n = rows.cols();
  particularRate.resize(n);
  FixedVectorMap<N> particular(particularRate.data(), n);
  particular.noalias() =
      rows.transpose() * (main.inverseGram(lambda) * Eigen::Vector2d(taskRate[0], taskRate[1]));
  result.jointRates = particularRate;
  twoRowTaskError(rows, taskRate, result);
  return true;
}

/// solveMainTaskTwoRows() for a J of two rows with N = 3 or Eigen::Dynamic columns.
inline bool solveMainTaskTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                 double tolerance, double lambda, Eigen::VectorXd& particularRate,
                                 VelocitySolution& result) {
  const Eigen::Index n = jacobian.cols();
  return n == 3 ? solveMainTaskTwoRows(TwoRowMap<3>(jacobian.data(), 2, 3), taskRate, tolerance,
                                       lambda, particularRate, result)
                : solveMainTaskTwoRows(TwoRowMap<Eigen::Dynamic>(jacobian.data(), 2, n), taskRate,
                                       tolerance, lambda, particularRate, result);
}

/// What one pass over the columns of J and of one secondary row c gives both task-priority
/// fast paths: G = J J^T as a, b, c, and J c^T and |c|^2.
struct TwoRowPrioritySums {
  double a{0.0};
  double b{0.0};
  double c{0.0};
  Eigen::Vector2d onRows{Eigen::Vector2d::Zero()};  // J c^T
  double squaredRow{0.0};                           // |c|^2
};

/// The sums of TwoRowPrioritySums in one pass: for these lengths the passes, not the
/// arithmetic, are the cost.
template <int N>
TwoRowPrioritySums twoRowPrioritySums(const TwoRowMap<N>& rows, const TaskRowMap<N>& secondary) {
  TwoRowPrioritySums sums;
  double onRows0 = 0.0;
  double onRows1 = 0.0;
  for (Eigen::Index j = 0; j < rows.cols(); ++j) {
    const double top = rows(0, j);
    const double bottom = rows(1, j);
    const double entry = secondary[j];
    sums.a += top * top;
    sums.b += top * bottom;
    sums.c += bottom * bottom;
    onRows0 += top * entry;
    onRows1 += bottom * entry;
    sums.squaredRow += entry * entry;
  }
  sums.onRows = Eigen::Vector2d(onRows0, onRows1);
  return sums;
}

/// The start both task-priority fast paths share with one secondary row c (`secondary`, its
/// rate `secondaryRate`): tests the rates, forms `sums` in one pass, factors J into `main` and
/// reports it. False when a rate is not finite or J is declined.
template <int N>
bool beginSecondaryTwoRows(const TwoRowMap<N>& rows, const Eigen::VectorXd& taskRate,
                           const TaskRowMap<N>& secondary, double secondaryRate, double tolerance,
                           TwoRowInverse<N>& main, TwoRowPrioritySums& sums,
                           VelocitySolution& result) {
  if (!std::isfinite(taskRate[0] + taskRate[1] + secondaryRate))
    return false;
  sums = twoRowPrioritySums(rows, secondary);
  if (!main.factorGram(rows, sums.a, sums.b, sums.c, tolerance))
    return false;
  main.report(result);
  return true;
}

/// Whether a single row of squared length `squared` counts as rank 1 against `tolerance`
/// (negative: the `pinv` one of one row, max(1, n) |row| epsilon, with |row| the length of
/// the row before projection, `squaredScale`), compared on squares.
inline bool singleRowKept(double squared, double squaredScale, Eigen::Index cols,
                          double tolerance) {
  if (tolerance >= 0.0)
    return squared > tolerance * tolerance;
  const double relative =
      static_cast<double>(std::max<Eigen::Index>(1, cols)) * std::numeric_limits<double>::epsilon();
  return squared > relative * relative * squaredScale;
}

}  // namespace redlab::detail
