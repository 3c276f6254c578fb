#include "redlab/methods/solvers/saturation_in_null_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "methods/solvers/solver_support.h"
#include "methods/solvers/two_row_inverse.h"

namespace redlab {
namespace {

// A rate this close to its bound is within it (a few ulps of a unit rate), and an a_i this small
// cannot be scaled into the box.
constexpr double kBoxTolerance = 1e-12;
constexpr double kNoBound = std::numeric_limits<double>::infinity();

bool withinBox(const Eigen::VectorXd& rate, const Eigen::VectorXd& lower,
               const Eigen::VectorXd& upper) {
  for (int i = 0; i < rate.size(); ++i)
    if (rate[i] < lower[i] - kBoxTolerance || rate[i] > upper[i] + kBoxTolerance)
      return false;
  return true;
}

double violation(double rate, double lower, double upper) {
  return std::max({0.0, lower - rate, rate - upper});
}

// (J W)^+ through SvdInverse, for any J.
class SvdSaturationFactor {
 public:
  SvdSaturationFactor(SvdInverse& svd, double tolerance) : svd_(svd), tolerance_(tolerance) {}

  bool compute(const Eigen::MatrixXd& weighted) {
    svd_.compute(weighted, tolerance_);
    return true;
  }
  bool report(const Eigen::MatrixXd& weighted, VelocitySolution& result) {
    detail::factorForResult(svd_, weighted, tolerance_, result);
    return true;
  }
  int rank() const { return svd_.rank(); }
  void apply(const Eigen::VectorXd& b, Eigen::VectorXd& out) const { svd_.apply(b, 0.0, out); }

 private:
  SvdInverse& svd_;
  double tolerance_;
};

// (J W)^+ = (J W)^T (U diag(1 / sigma^2) U^T) for a J of two rows, from TwoRowInverse. It reads
// the J W it was computed from, so that matrix must stay unchanged until the next compute().
template <int N>
class TwoRowSaturationFactor {
 public:
  explicit TwoRowSaturationFactor(double tolerance) : tolerance_(tolerance) {}

  bool compute(const Eigen::MatrixXd& weighted) {
    weighted_ = &weighted;
    if (!factor_.factor(rows(), tolerance_))
      return false;
    inverseGram_ = factor_.inverseGram(0.0);
    return true;
  }
  bool report(const Eigen::MatrixXd& weighted, VelocitySolution& result) {
    if (!compute(weighted))
      return false;
    factor_.report(result);
    return true;
  }
  int rank() const { return factor_.rank(); }
  void apply(const Eigen::VectorXd& b, Eigen::VectorXd& out) const {
    const Eigen::Index n = weighted_->cols();
    out.resize(n);
    detail::FixedVectorMap<N>(out.data(), n).noalias() =
        rows().transpose() * (inverseGram_ * Eigen::Vector2d(b[0], b[1]));
  }

 private:
  detail::TwoRowMap<N> rows() const {
    return detail::TwoRowMap<N>(weighted_->data(), 2, weighted_->cols());
  }

  detail::TwoRowInverse<N> factor_;
  Eigen::Matrix2d inverseGram_{Eigen::Matrix2d::Zero()};
  const Eigen::MatrixXd* weighted_{nullptr};
  double tolerance_;
};

}  // namespace

void computeRateBox(const ArmModel& model, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& rateLimits, double timeStep, Eigen::VectorXd& lower,
                    Eigen::VectorXd& upper) {
  const int n = model.dof();
  if (q.size() != n || rateLimits.size() != n)
    throw std::invalid_argument("sns needs one posture entry and one rate bound per joint (" +
                                std::to_string(n) + ")");
  upper = rateLimits;
  lower = -rateLimits;
  if (!(timeStep > 0.0))
    return;
  for (int i = 0; i < n; ++i) {
    const std::optional<JointLimits>& limits = model.joints[i].limits;
    if (!limits)
      continue;
    // An infinite side of a one-sided limit gives an infinite quotient, which min/max ignore.
    upper[i] = std::min(upper[i], (limits->upper - q[i]) / timeStep);
    lower[i] = std::max(lower[i], (limits->lower - q[i]) / timeStep);
  }
}

SaturationInNullSpaceSolver::SaturationInNullSpaceSolver(SaturationInNullSpaceOptions options)
    : options_(options) {}

template <typename Factor>
void SaturationInNullSpaceSolver::rateFor(const Factor& factor, const Eigen::MatrixXd& jacobian,
                                          const Eigen::VectorXd& taskRate, double scale,
                                          const Eigen::VectorXd& selection,
                                          const Eigen::VectorXd& nullRate, Eigen::VectorXd& out) {
  residual_ = scale * taskRate;
  residual_.noalias() -= jacobian * nullRate;
  factor.apply(residual_, rest_);
  out = nullRate;
  for (int i = 0; i < out.size(); ++i)
    if (selection[i] > 0.0)
      out[i] += rest_[i];
}

template <typename Factor>
bool SaturationInNullSpaceSolver::saturate(Factor& factor, const Eigen::MatrixXd& jacobian,
                                           const Eigen::VectorXd& taskRate,
                                           const Eigen::VectorXd& lower,
                                           const Eigen::VectorXd& upper,
                                           SaturationInNullSpaceResult& result) {
  const int n = static_cast<int>(jacobian.cols());
  const int m = static_cast<int>(jacobian.rows());
  // The first pass, W = I and q-dot_N = 0, is q-dot = J^+ x-dot (the loop's formula gives the
  // same bits: x-dot - J 0 = x-dot). Most steps of a run end here, so the loop's state is set up
  // only when a joint leaves its box.
  if (!factor.report(jacobian, result))
    return false;
  result.iterations = 1;
  factor.apply(taskRate, result.jointRates);
  selection_.setOnes(n);
  if (withinBox(result.jointRates, lower, upper)) {
    result.taskScale = 1.0;
    result.saturatedJoints.clear();
    return true;
  }
  rate_ = result.jointRates;
  nullRate_.setZero(n);
  saturated_.clear();
  double bestScale = 0.0;
  bestSelection_ = selection_;
  bestNullRate_ = nullRate_;
  bestSaturated_.clear();
  weighted_ = jacobian;

  // Every pass saturates one more joint, and with all n saturated J W = 0 has rank 0 < m.
  // Each pass starts from the rate_ the previous one (or the first pass above) left outside.
  for (;;) {
    // q-dot(s) = b + s a for the free joints; the saturated ones have a_i = 0 exactly.
    factor.apply(taskRate, taskPart_);
    double scaleMax = kNoBound;
    double scaleMin = -kNoBound;
    int critical = -1;
    bool blocked = false;
    for (int i = 0; i < n; ++i) {
      if (selection_[i] == 0.0)
        continue;
      const double a = taskPart_[i];
      const double b = rate_[i] - a;
      if (std::abs(a) > kBoxTolerance) {
        double low = (lower[i] - b) / a;
        double high = (upper[i] - b) / a;
        if (a < 0.0)
          std::swap(low, high);
        if (high < scaleMax) {
          scaleMax = high;
          critical = i;
        }
        scaleMin = std::max(scaleMin, low);
      } else if (b < lower[i] - kBoxTolerance || b > upper[i] + kBoxTolerance) {
        blocked = true;  // no scale of the task moves this joint back into its box
      }
    }
    const bool infeasible = blocked || scaleMin > scaleMax || scaleMax < 0.0 || scaleMin > 1.0;
    const double scale = infeasible ? 0.0 : std::min(scaleMax, 1.0);
    if (scale > bestScale) {
      bestScale = scale;
      bestSelection_ = selection_;
      bestNullRate_ = nullRate_;
      bestSaturated_ = saturated_;
    }
    if (critical < 0) {
      // Only joints the task cannot move are outside: saturate the worst of them.
      double worst = -1.0;
      for (int i = 0; i < n; ++i) {
        const double off = violation(rate_[i], lower[i], upper[i]);
        if (selection_[i] > 0.0 && off > worst) {
          worst = off;
          critical = i;
        }
      }
    }
    selection_[critical] = 0.0;
    nullRate_[critical] = rate_[critical] > upper[critical] ? upper[critical] : lower[critical];
    saturated_.push_back(critical);
    // J W with W = diag(selection): the saturated columns of J set to zero.
    weighted_.col(critical).setZero();
    if (!factor.compute(weighted_))
      return false;
    if (factor.rank() < m) {
      weighted_ = jacobian;
      for (int i = 0; i < n; ++i)
        if (bestSelection_[i] == 0.0)
          weighted_.col(i).setZero();
      if (!factor.compute(weighted_))
        return false;
      selection_ = bestSelection_;
      rateFor(factor, jacobian, taskRate, bestScale, bestSelection_, bestNullRate_,
              result.jointRates);
      result.taskScale = bestScale;
      result.saturatedJoints = bestSaturated_;
      return true;
    }
    ++result.iterations;
    rateFor(factor, jacobian, taskRate, 1.0, selection_, nullRate_, rate_);
    if (withinBox(rate_, lower, upper)) {
      result.jointRates = rate_;
      result.taskScale = 1.0;
      result.saturatedJoints = saturated_;
      return true;
    }
  }
}

template <int N>
bool SaturationInNullSpaceSolver::saturateTwoRows(const Eigen::MatrixXd& jacobian,
                                                  const Eigen::VectorXd& taskRate,
                                                  const Eigen::VectorXd& lower,
                                                  const Eigen::VectorXd& upper,
                                                  SaturationInNullSpaceResult& result) {
  TwoRowSaturationFactor<N> factor(options_.rankTolerance);
  if (!saturate(factor, jacobian, taskRate, lower, upper, result))
    return false;
  detail::twoRowTaskError(detail::TwoRowMap<N>(jacobian.data(), 2, jacobian.cols()), taskRate,
                          result);
  return true;
}

void SaturationInNullSpaceSolver::solve(const Eigen::MatrixXd& jacobian,
                                        const Eigen::VectorXd& taskRate,
                                        const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                        SaturationInNullSpaceResult& result) {
  detail::checkMainTask(jacobian, taskRate);
  const int n = static_cast<int>(jacobian.cols());
  const int m = static_cast<int>(jacobian.rows());
  if (lower.size() != n || upper.size() != n)
    throw std::invalid_argument("sns needs one rate bound per joint (" + std::to_string(n) + ")");
  detail::beginSolve(result, true);
  result.taskScale = 1.0;
  result.saturatedJoints.clear();
  result.iterations = 0;
  result.lower = lower;
  result.upper = upper;
  const bool boundsNaN = lower.hasNaN() || upper.hasNaN();
  const double tolerance = options_.rankTolerance;
  // The closed form tests J and x-dot itself (its sums are not finite otherwise).
  if (m == 2 && n >= 2 && !options_.keepMatrices && !boundsNaN &&
      std::isfinite(taskRate[0] + taskRate[1])) {
    const bool solved =
        n == 3 ? saturateTwoRows<3>(jacobian, taskRate, lower, upper, result)
               : saturateTwoRows<Eigen::Dynamic>(jacobian, taskRate, lower, upper, result);
    if (solved)
      return;
  }
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  if (boundsNaN) {
    detail::markFailed(result, SolveStatus::InvalidInput, "the sns rate bounds are NaN", n, m);
    return;
  }
  SvdSaturationFactor factor(svd_, tolerance);
  saturate(factor, jacobian, taskRate, lower, upper, result);
  detail::computeTaskError(jacobian, taskRate, result);
  if (options_.keepMatrices) {
    result.selection = selection_;
    svd_.inverse(0.0, result.weightedInverse);
    for (int i = 0; i < n; ++i)
      if (selection_[i] == 0.0)
        result.weightedInverse.row(i).setZero();
  }
}

}  // namespace redlab
