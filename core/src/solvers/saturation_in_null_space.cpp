#include "redlab/solvers/saturation_in_null_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solvers/solver_support.h"

namespace redlab {
namespace {

// A rate this close to its bound is within it (the 1e-12), and an a_i this small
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

void SaturationInNullSpaceSolver::rateFor(const Eigen::MatrixXd& jacobian,
                                          const Eigen::VectorXd& taskRate, double scale,
                                          const Eigen::VectorXd& selection,
                                          const Eigen::VectorXd& nullRate, Eigen::VectorXd& out) {
  residual_ = scale * taskRate;
  residual_.noalias() -= jacobian * nullRate;
  svd_.apply(residual_, 0.0, rest_);
  out = nullRate;
  for (int i = 0; i < out.size(); ++i)
    if (selection[i] > 0.0)
      out[i] += rest_[i];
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
  if (detail::rejectNonFinite(jacobian, taskRate, result))
    return;
  if (lower.hasNaN() || upper.hasNaN()) {
    detail::markFailed(result, SolveStatus::InvalidInput, "the sns rate bounds are NaN", n, m);
    return;
  }

  selection_.setOnes(n);
  nullRate_.setZero(n);
  saturated_.clear();
  double bestScale = 0.0;
  bestSelection_ = selection_;
  bestNullRate_ = nullRate_;
  bestSaturated_.clear();

  weighted_ = jacobian;
  detail::factorForResult(svd_, weighted_, options_.rankTolerance, result);

  bool done = false;
  // Every pass saturates one more joint, and with all n saturated J W = 0 has rank 0 < m.
  while (!done) {
    ++result.iterations;
    rateFor(jacobian, taskRate, 1.0, selection_, nullRate_, rate_);
    if (withinBox(rate_, lower, upper)) {
      result.jointRates = rate_;
      result.taskScale = 1.0;
      result.saturatedJoints = saturated_;
      done = true;
      break;
    }
    // q-dot(s) = b + s a for the free joints; the saturated ones have a_i = 0 exactly.
    svd_.apply(taskRate, 0.0, taskPart_);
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
    weighted_ = jacobian * selection_.asDiagonal();
    svd_.compute(weighted_, options_.rankTolerance);
    if (svd_.rank() < m) {
      weighted_ = jacobian * bestSelection_.asDiagonal();
      svd_.compute(weighted_, options_.rankTolerance);
      selection_ = bestSelection_;
      rateFor(jacobian, taskRate, bestScale, bestSelection_, bestNullRate_, result.jointRates);
      result.taskScale = bestScale;
      result.saturatedJoints = bestSaturated_;
      done = true;
    }
  }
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
