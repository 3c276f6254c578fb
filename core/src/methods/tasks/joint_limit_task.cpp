#include "redlab/methods/tasks/joint_limit_task.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "redlab/math_constants.h"

namespace redlab {

double jointLimitWeight(double q, const JointLimits& limits, double w0) {
  const double tau = limits.buffer;
  if (q < limits.lower || q > limits.upper)
    return w0;
  // Inside the range: distance to the nearer limit decides, so overlapping buffers (a range
  // narrower than 2 tau) still give a continuous weight.
  const double gap = std::min(q - limits.lower, limits.upper - q);
  if (!(gap <= tau))
    return 0.0;
  if (tau == 0.0)
    return w0;
  return 0.5 * w0 * (1.0 + std::cos(kPi * gap / tau));
}

JointLimitTask::JointLimitTask(double w0, double recoveryGain)
    : w0_(w0), recoveryGain_(recoveryGain) {
  if (!std::isfinite(w0) || w0 <= 0.0)
    throw std::invalid_argument("W_0 must be a number > 0");
  if (!std::isfinite(recoveryGain) || recoveryGain < 0.0)
    throw std::invalid_argument("joint-limit recovery gain must be a number >= 0");
}

void JointLimitTask::evaluate(const ArmModel& model, const Eigen::VectorXd& q, const Environment&,
                              TaskBlock& block) const {
  const int n = model.dof();
  if (block.rows() != n || block.jacobian.cols() != n)
    block.resize(n, n);
  block.name = name();
  block.jacobian.setIdentity();
  block.desiredRate.setZero();
  for (int i = 0; i < n; ++i) {
    const auto& limits = model.joints[i].limits;
    block.weights[i] = limits ? jointLimitWeight(q[i], *limits, w0_) : 0.0;
    // Past a limit the weight is W_0 (Eq. 2.74); the recovery term drives the joint back.
    if (limits && q[i] < limits->lower)
      block.desiredRate[i] = -recoveryGain_ * (q[i] - limits->lower);
    else if (limits && q[i] > limits->upper)
      block.desiredRate[i] = -recoveryGain_ * (q[i] - limits->upper);
  }
}

}  // namespace redlab
