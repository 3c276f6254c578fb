#include "redlab/methods/solvers/selectively_damped.h"

#include <cmath>
#include <stdexcept>

#include "methods/solvers/solver_support.h"
#include "methods/solvers/two_row_inverse.h"

namespace redlab {
namespace {

// clamp(w, d) of Buss and Kim: w itself when max_j |w_j| <= d, else w scaled to that bound.
// True when it scaled.
template <typename Vector>
bool clampToMaxAbs(Vector& w, double bound) {
  const double largest = w.size() > 0 ? w.cwiseAbs().maxCoeff() : 0.0;
  if (largest <= bound)
    return false;
  w *= bound / largest;
  return true;
}

// The planar position task (m = 2) from the closed-form factor of J, in two passes over the
// columns instead of one per vector. With w_i = J^T u_i (so v_i = w_i / sigma_i), every
// quantity of a direction is a scalar of one pass: M_i = sum_j |w_ji| rho_j / sigma_i^2, and
// phi_i = k_i w_i with k_i = alpha_i / sigma_i^2 scaled down when |k_i| max_j |w_ji| exceeds
// gamma_i. The sum is then q-dot = J^T (k_1 u_1 + k_2 u_2). False when J is declined by
// TwoRowInverse or J or x-dot is not finite; then nothing in `result` may be used.
template <int N>
bool solveSelectiveTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                           const SelectivelyDampedOptions& options,
                           SelectivelyDampedResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  detail::TwoRowInverse<N> factor;
  if (!std::isfinite(taskRate[0] + taskRate[1]) || !factor.factor(rows, options.rankTolerance))
    return false;
  factor.report(result);
  result.directionBounds.setZero(2);
  result.jointMotionRatios.setZero(2);
  const Eigen::Matrix2d u = factor.leftVectors();
  double motion[2] = {0.0, 0.0};  // sum_j |w_ji| rho_j
  double peak[2] = {0.0, 0.0};    // max_j |w_ji|
  const auto addColumn = [&](Eigen::Index j, double columnNorm) {
    for (int i = 0; i < 2; ++i) {
      const double along = std::abs(u(0, i) * rows(0, j) + u(1, i) * rows(1, j));
      motion[i] += along * columnNorm;
      peak[i] = std::max(peak[i], along);
    }
  };
  // Two columns at a time, so that their rho_j take one packed square root.
  Eigen::Index j = 0;
  for (; j + 1 < n; j += 2) {
    const Eigen::Array2d squares(rows.col(j).squaredNorm(), rows.col(j + 1).squaredNorm());
    const Eigen::Array2d norms = squares.sqrt();
    addColumn(j, norms[0]);
    addColumn(j + 1, norms[1]);
  }
  if (j < n)
    addColumn(j, rows.col(j).norm());
  const Eigen::Vector2d rate(taskRate[0], taskRate[1]);
  Eigen::Vector2d combined = Eigen::Vector2d::Zero();  // k_1 u_1 + k_2 u_2
  for (int i = 0; i < factor.rank(); ++i) {
    const double sigma = i == 0 ? factor.largest() : factor.smallest();
    const double squared = sigma * sigma;
    const double alpha = u.col(i).dot(rate);
    // The tests compare products, so that no decision waits for a division: gamma_i < gamma_max
    // when M_i > 1, and the share is clamped when |alpha_i| max_j |w_ji| / sigma_i^2 > gamma_i.
    const bool bounded = motion[i] > squared;
    const double bound = bounded ? options.gammaMax * squared / motion[i] : options.gammaMax;
    const double demand = std::abs(alpha) * peak[i];
    const bool clamped = bounded ? demand * motion[i] > options.gammaMax * squared * squared
                                 : demand > options.gammaMax * squared;
    const double gain = clamped ? std::copysign(bound / peak[i], alpha) : alpha / squared;
    combined += gain * u.col(i);
    result.directionBounds[i] = bound;
    result.jointMotionRatios[i] = motion[i] / squared;
  }
  result.jointRates.resize(n);
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  rates.noalias() = rows.transpose() * combined;
  result.clampedTotal = clampToMaxAbs(rates, options.gammaMax);
  detail::twoRowTaskError(rows, taskRate, result);
  return true;
}

}  // namespace

SelectivelyDampedSolver::SelectivelyDampedSolver(SelectivelyDampedOptions options) {
  setOptions(options);
}

void SelectivelyDampedSolver::setOptions(const SelectivelyDampedOptions& options) {
  if (!std::isfinite(options.gammaMax) || options.gammaMax <= 0.0)
    throw std::invalid_argument("gamma_max of sdls must be a finite number > 0");
  options_ = options;
}

void SelectivelyDampedSolver::solve(const Eigen::MatrixXd& jacobian,
                                    const Eigen::VectorXd& taskRate,
                                    SelectivelyDampedResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  const int n = static_cast<int>(jacobian.cols());
  detail::beginSolve(result, true);
  result.clampedTotal = false;
  if (jacobian.rows() == 2 && n >= 2) {
    const bool solved =
        n == 3 ? solveSelectiveTwoRows<3>(jacobian, taskRate, options_, result)
               : solveSelectiveTwoRows<Eigen::Dynamic>(jacobian, taskRate, options_, result);
    if (solved)
      return;
  }
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  detail::factorForResult(svd_, jacobian, options_.rankTolerance, result);
  const Eigen::VectorXd& sigma = svd_.singularValues();
  const int count = static_cast<int>(sigma.size());
  result.directionBounds.setZero(count);
  result.jointMotionRatios.setZero(count);

  columnNorms_ = jacobian.colwise().norm().transpose();
  result.jointRates.setZero(n);
  const Eigen::MatrixXd& u = svd_.u();
  const Eigen::MatrixXd& v = svd_.v();
  for (int i = 0; i < svd_.rank(); ++i) {
    const double alpha = u.col(i).dot(taskRate);
    const double ratio = v.col(i).cwiseAbs().dot(columnNorms_) / sigma[i];
    const double bound = options_.gammaMax * std::min(1.0, 1.0 / ratio);
    share_ = (alpha / sigma[i]) * v.col(i);
    clampToMaxAbs(share_, bound);
    result.jointRates += share_;
    result.directionBounds[i] = bound;
    result.jointMotionRatios[i] = ratio;
  }
  result.clampedTotal = clampToMaxAbs(result.jointRates, options_.gammaMax);
  detail::computeTaskError(jacobian, taskRate, result);
}

}  // namespace redlab
