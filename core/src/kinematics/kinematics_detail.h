#pragma once
// Kinematics the core's own loops combine; internal to the core library.

#include <cmath>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::detail {

/// One pass over the chain: calls visit(i, x_i, y_i, angle, cos, sin) for every frame point
/// i = 0 ... n, with the direction angle of link i (for i = n, of the last link). The
/// Jacobians, the forward kinematics and the obstacle task are all built from it. It does not
/// check q; the callers do.
template <typename Visit>
void walkChain(const ArmModel& model, const Eigen::VectorXd& q, Visit&& visit) {
  double angle = 0.0;
  double c = 1.0;
  double s = 0.0;
  double x = 0.0;
  double y = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    double advance = joint.length;
    if (joint.type == JointType::Revolute) {
      angle += q[i];
      c = std::cos(angle);
      s = std::sin(angle);
    } else {
      advance += q[i];
    }
    visit(i, x, y, angle, c, s);
    x += advance * c;
    y += advance * s;
  }
  visit(model.dof(), x, y, angle, c, s);
}

/// J_e(q) and x = f(q) from one walk along the chain. A trajectory step needs both at the
/// same posture, and computing them separately repeats every sine and cosine. It does not
/// check q: the run's loop has (one entry per joint, finite), once per step.
void endEffectorJacobianAndPose(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                                Eigen::MatrixXd& jacobian, Eigen::VectorXd& x);

}  // namespace redlab::detail
