#include "redlab/methods/tasks/additional_task.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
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

JointPositionTask::JointPositionTask(Eigen::VectorXd desiredRates, Eigen::VectorXd weights,
                                     std::vector<int> joints)
    : desiredRates_(std::move(desiredRates)),
      weights_(std::move(weights)),
      joints_(std::move(joints)) {
  if (!desiredRates_.allFinite())
    throw std::invalid_argument("joint rates are not finite");
  if (!weights_.allFinite() || (weights_.array() < 0.0).any())
    throw std::invalid_argument("joint weights must be finite numbers >= 0");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i] < 0)
      throw std::invalid_argument("joint position task: joint indices must be >= 0");
    if (std::find(joints_.begin(), joints_.begin() + static_cast<std::ptrdiff_t>(i), joints_[i]) !=
        joints_.begin() + static_cast<std::ptrdiff_t>(i))
      throw std::invalid_argument("joint position task: joint " + std::to_string(joints_[i] + 1) +
                                  " is listed twice");
  }
}

void JointPositionTask::evaluate(const ArmModel& model, const Eigen::VectorXd&, const Environment&,
                                 TaskBlock& block) const {
  const int n = model.dof();
  const int rows = joints_.empty() ? n : static_cast<int>(joints_.size());
  if ((desiredRates_.size() != 0 && desiredRates_.size() != rows) ||
      (weights_.size() != 0 && weights_.size() != rows))
    throw std::invalid_argument("joint position task: rates and weights need " +
                                std::to_string(rows) + " entries");
  for (int joint : joints_)
    if (joint >= n)
      throw std::invalid_argument("joint position task: joint " + std::to_string(joint + 1) +
                                  " is beyond the arm's " + std::to_string(n));
  if (block.rows() != rows || block.jacobian.cols() != n)
    block.resize(rows, n);
  block.name = name();
  if (joints_.empty()) {
    block.jacobian.setIdentity();
  } else {
    block.jacobian.setZero();
    for (int r = 0; r < rows; ++r)
      block.jacobian(r, joints_[static_cast<std::size_t>(r)]) = 1.0;
  }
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
