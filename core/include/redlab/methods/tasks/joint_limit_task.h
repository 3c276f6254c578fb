#pragma once
/// \file
/// Joint limit avoidance by inequality constraints (Sec. 2.4.1.1, Eq. 2.74-2.77).

#include <string>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/tasks/additional_task.h"

namespace redlab {

/// The weight W_c,ii of Eq. 2.74 for one joint: W0 beyond a limit, a cosine blend from 0 to W0
/// across the buffer of width tau inside each limit, 0 in the free middle of the range.
/// `lower` may be -infinity and `upper` +infinity for a one-sided limit (Example 2.7 gives only
/// q2max). tau must be > 0; with tau = 0 the weight jumps from 0 to W0 at the limit.
double jointLimitWeight(double q, const JointLimits& limits, double w0);

/// z = q, J_c = I, z-dot^d = 0 (Eq. 2.75-2.77) with the weights of Eq. 2.74 taken from each
/// joint's limits and buffer in the model. Joints without limits get weight 0 (inactive), so
/// the task is part-time and meant for configuration control.
///
/// The book's task only stops a joint from moving further toward its limit, so a joint that
/// is already past one (dragged there, started there, or left there by a method that ignores
/// the task) stays outside its range. With a recovery gain k_q > 0, a joint beyond a limit
/// asks for z-dot^d_i = -k_q (q_i - q_limit), which brings it back with time constant 1/k_q.
class JointLimitTask final : public AdditionalTask {
 public:
  /// `w0` is the weight coefficient W_0 (> 0), e.g. 50 in Example 2.7; `recoveryGain` k_q >= 0
  /// (1/s), 0 for the book's task. Throws std::invalid_argument otherwise.
  explicit JointLimitTask(double w0, double recoveryGain = 0.0);
  std::string name() const override { return "joint limits"; }
  int rowCount(const ArmModel& model, const Environment&) const override { return model.dof(); }
  void evaluate(const ArmModel& model, const Eigen::VectorXd& q, const Environment& environment,
                TaskBlock& block) const override;
  double w0() const { return w0_; }
  double recoveryGain() const { return recoveryGain_; }

 private:
  double w0_;
  double recoveryGain_;
};

}  // namespace redlab
