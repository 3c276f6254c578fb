#include "redlab/tasks/additional_task.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace redlab {

OrientationTask::OrientationTask(double desiredRate, double weight)
    : desiredRate_(desiredRate), weight_(weight) {
  if (!std::isfinite(desiredRate))
    throw std::invalid_argument("orientation rate is not finite");
  if (!std::isfinite(weight) || weight < 0.0)
    throw std::invalid_argument("orientation weight must be a finite number >= 0");
}

void OrientationTask::evaluate(const ArmModel& model, const Eigen::VectorXd&, const Environment&,
                               TaskBlock& block) const {
  const int n = model.dof();
  if (block.rows() != 1 || block.jacobian.cols() != n)
    block.resize(1, n);
  block.name = name();
  for (int j = 0; j < n; ++j)
    block.jacobian(0, j) = model.joints[j].type == JointType::Revolute ? 1.0 : 0.0;
  block.desiredRate[0] = desiredRate_;
  block.weights[0] = weight_;
}

JointPositionTask::JointPositionTask(Eigen::VectorXd desiredRates, Eigen::VectorXd weights)
    : desiredRates_(std::move(desiredRates)), weights_(std::move(weights)) {
  if (!desiredRates_.allFinite())
    throw std::invalid_argument("joint rates are not finite");
  if (!weights_.allFinite() || (weights_.array() < 0.0).any())
    throw std::invalid_argument("joint weights must be finite numbers >= 0");
}

void JointPositionTask::evaluate(const ArmModel& model, const Eigen::VectorXd&, const Environment&,
                                 TaskBlock& block) const {
  const int n = model.dof();
  if ((desiredRates_.size() != 0 && desiredRates_.size() != n) ||
      (weights_.size() != 0 && weights_.size() != n))
    throw std::invalid_argument("joint position task: rates and weights need " + std::to_string(n) +
                                " entries");
  if (block.rows() != n || block.jacobian.cols() != n)
    block.resize(n, n);
  block.name = name();
  block.jacobian.setIdentity();
  if (desiredRates_.size())
    block.desiredRate = desiredRates_;
  else
    block.desiredRate.setZero();
  if (weights_.size())
    block.weights = weights_;
  else
    block.weights.setOnes();
}

}  // namespace redlab
