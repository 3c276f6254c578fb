#include "redlab/solvers/selectively_damped.h"

#include <cmath>
#include <stdexcept>

#include "solvers/solver_support.h"
#include "solvers/two_row_inverse.h"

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

// The planar position task (m = 2) in fixed-size arithmetic from the closed-form factor of J:
// v_i = J^T u_i / sigma_i, formed into `share` one direction at a time, and rho_j into
// `columnNorms`. False when J is declined by TwoRowInverse or J or x-dot is not finite; then
// nothing in `result` may be used.
template <int N>
bool solveSelectiveTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                           const SelectivelyDampedOptions& options, Eigen::VectorXd& columnNorms,
                           Eigen::VectorXd& share, SelectivelyDampedResult& result) {
  const Eigen::Index n = jacobian.cols();
  const detail::TwoRowMap<N> rows(jacobian.data(), 2, n);
  detail::TwoRowInverse<N> factor;
  if (!std::isfinite(taskRate[0] + taskRate[1]) || !factor.factor(rows, options.rankTolerance))
    return false;
  factor.report(result);
  result.directionBounds.setZero(2);
  result.jointMotionRatios.setZero(2);
  columnNorms.resize(n);
  detail::FixedVectorMap<N> norms(columnNorms.data(), n);
  norms = rows.colwise().norm().transpose();
  share.resize(n);
  detail::FixedVectorMap<N> direction(share.data(), n);
  result.jointRates.resize(n);
  detail::FixedVectorMap<N> rates(result.jointRates.data(), n);
  rates.setZero();
  const Eigen::Vector2d rate(taskRate[0], taskRate[1]);
  const Eigen::Matrix2d u = factor.leftVectors();
  for (int i = 0; i < factor.rank(); ++i) {
    const double sigma = i == 0 ? factor.largest() : factor.smallest();
    const double alpha = u.col(i).dot(rate);
    direction.noalias() = rows.transpose() * u.col(i);
    direction /= sigma;  // v_i
    const double ratio = direction.cwiseAbs().dot(norms) / sigma;
    const double bound = options.gammaMax * std::min(1.0, 1.0 / ratio);
    direction *= alpha / sigma;
    clampToMaxAbs(direction, bound);
    rates += direction;
    result.directionBounds[i] = bound;
    result.jointMotionRatios[i] = ratio;
  }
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
    const bool solved = n == 3 ? solveSelectiveTwoRows<3>(jacobian, taskRate, options_,
                                                          columnNorms_, share_, result)
                               : solveSelectiveTwoRows<Eigen::Dynamic>(
                                     jacobian, taskRate, options_, columnNorms_, share_, result);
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
