#include "redlab/solvers/selectively_damped.h"

#include <cmath>
#include <stdexcept>

#include "solvers/solver_support.h"

namespace redlab {
namespace {

// clamp(w, d) of Buss and Kim: w itself when max_j |w_j| <= d, else w scaled to that bound.
// True when it scaled.
bool clampToMaxAbs(Eigen::VectorXd& w, double bound) {
  const double largest = w.size() > 0 ? w.cwiseAbs().maxCoeff() : 0.0;
  if (largest <= bound)
    return false;
  w *= bound / largest;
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
