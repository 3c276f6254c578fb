#include "redlab/methods/costs.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace redlab {

namespace {

void checkWeights(const JointRangeWeights& w) {
  if (w.centre.size() != w.range.size())
    throw std::invalid_argument("joint range cost: centre and range sizes differ");
  if (w.gain.size() != 0 && w.gain.size() != w.range.size())
    throw std::invalid_argument("joint range cost: K needs one entry per joint");
  if (!w.centre.allFinite() || !w.range.allFinite() || !w.gain.allFinite())
    throw std::invalid_argument("joint range cost: values must be finite");
  if ((w.range.array() <= 0.0).any())
    throw std::invalid_argument("joint range cost: every range Delta q must be > 0");
}

void checkPostureSize(const JointRangeWeights& w, const Eigen::VectorXd& q) {
  if (q.size() != w.range.size())
    throw std::invalid_argument("joint range cost: posture has the wrong number of joints");
}

double gainOf(const JointRangeWeights& w, int i) {
  return w.gain.size() ? w.gain[i] : 1.0;
}

}  // namespace

void gradientProjectionVector(const CostFunction& cost, const Eigen::VectorXd& q, double gain,
                              Eigen::VectorXd& secondary) {
  cost.gradient(q, secondary);
  secondary *= -gain;
}

QuadraticJointRangeCost::QuadraticJointRangeCost(JointRangeWeights weights)
    : weights_(std::move(weights)) {
  checkWeights(weights_);
}

double QuadraticJointRangeCost::value(const Eigen::VectorXd& q) const {
  checkPostureSize(weights_, q);
  double sum = 0.0;
  for (int i = 0; i < q.size(); ++i) {
    const double y = gainOf(weights_, i) * (q[i] - weights_.centre[i]) / weights_.range[i];
    sum += y * y;
  }
  return sum;
}

void QuadraticJointRangeCost::gradient(const Eigen::VectorXd& q, Eigen::VectorXd& g) const {
  checkPostureSize(weights_, q);
  g.resize(q.size());
  for (int i = 0; i < q.size(); ++i) {
    const double k = gainOf(weights_, i) / weights_.range[i];
    g[i] = 2.0 * k * k * (q[i] - weights_.centre[i]);
  }
}

PNormJointRangeCost::PNormJointRangeCost(JointRangeWeights weights, double p)
    : weights_(std::move(weights)), p_(p) {
  checkWeights(weights_);
  if (!std::isfinite(p) || p < 1.0)
    throw std::invalid_argument("p must be a number >= 1");
}

double PNormJointRangeCost::value(const Eigen::VectorXd& q) const {
  checkPostureSize(weights_, q);
  double sum = 0.0;
  for (int i = 0; i < q.size(); ++i) {
    const double y = gainOf(weights_, i) * (q[i] - weights_.centre[i]) / weights_.range[i];
    sum += std::pow(std::abs(y), p_);
  }
  return std::pow(sum, 1.0 / p_);
}

void PNormJointRangeCost::gradient(const Eigen::VectorXd& q, Eigen::VectorXd& g) const {
  checkPostureSize(weights_, q);
  g.setZero(q.size());
  const double phi = value(q);
  // d/dq_i (sum |y|^p)^(1/p) = (|y_i| / Phi)^(p-1) sgn(y_i) dy_i/dq_i. Where |y_i| has a kink
  // (y_i = 0 with Phi = 0, or p = 1) the one-sided derivative for q_i >= q_ci is used, the
  // branch Example 2.8 takes in Eq. 2.93.
  for (int i = 0; i < q.size(); ++i) {
    const double k = gainOf(weights_, i) / weights_.range[i];
    const double y = k * (q[i] - weights_.centre[i]);
    if (y == 0.0) {
      if (phi == 0.0 || p_ == 1.0)
        g[i] = std::abs(k);
      continue;
    }
    const double sign = y > 0.0 ? 1.0 : -1.0;
    g[i] = std::pow(std::abs(y) / phi, p_ - 1.0) * sign * k;
  }
}

LambdaCost::LambdaCost(std::string name, Value value, Gradient gradient)
    : name_(std::move(name)), value_(std::move(value)), gradient_(std::move(gradient)) {}

}  // namespace redlab
