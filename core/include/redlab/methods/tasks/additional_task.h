#pragma once
/// \file
/// Reusable additional tasks that produce (J_c, z-dot^d, W_c) for the current posture.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {

/// An additional task z = g(q) (Sec. 2.2.1.2, 2.2.2.2). Implementations are small and
/// stateless apart from their parameters, so configuration control, the augmented Jacobian
/// and the GUI can compose them without special cases. What changes from step to step (the
/// obstacles) is not a parameter: it arrives as the Environment of each evaluation.
class AdditionalTask {
 public:
  virtual ~AdditionalTask() = default;
  /// Short label used in results and the CLI ("orientation", "joint positions", ...).
  virtual std::string name() const = 0;
  /// Number of rows k the task has for this model among these surroundings.
  virtual int rowCount(const ArmModel& model, const Environment& environment) const = 0;
  /// Fills `block` for posture q; reuses the block's storage when it has the size already.
  virtual void evaluate(const ArmModel& model, const Eigen::VectorXd& q,
                        const Environment& environment, TaskBlock& block) const = 0;
};

/// The end-effector orientation phi = sum of revolute angles as a one-row task (Example 2.3):
/// J_c has a 1 for every revolute joint and 0 for every prismatic one, so [0 1 1] for the PRR
/// arm (Eq. 2.38).
class OrientationTask final : public AdditionalTask {
 public:
  OrientationTask(double desiredRate, double weight = 1.0);
  std::string name() const override { return "orientation"; }
  int rowCount(const ArmModel&, const Environment&) const override { return 1; }
  void evaluate(const ArmModel& model, const Eigen::VectorXd& q, const Environment& environment,
                TaskBlock& block) const override;

 private:
  double desiredRate_;
  double weight_;
};

/// The joint positions themselves as a task, z = q, J_c = I (Eq. 2.75-2.76), or only chosen
/// joints, z = (q_i, ...), J_c = the rows i of I: holding one joint of a 3-joint arm gives the
/// augmented Jacobian (Eq. 2.36) its n - m = 1 row. Desired rates default to zero (Eq. 2.77)
/// and the weights to one; both have one entry per row.
class JointPositionTask final : public AdditionalTask {
 public:
  /// Empty vectors select zero rates and unit weights; otherwise they must have one entry per
  /// row. `joints` lists the held joints (0-based, distinct); empty means every joint.
  JointPositionTask(Eigen::VectorXd desiredRates = {}, Eigen::VectorXd weights = {},
                    std::vector<int> joints = {});
  std::string name() const override { return "joint positions"; }
  int rowCount(const ArmModel& model, const Environment&) const override {
    return joints_.empty() ? model.dof() : static_cast<int>(joints_.size());
  }
  void evaluate(const ArmModel& model, const Eigen::VectorXd& q, const Environment& environment,
                TaskBlock& block) const override;

 private:
  Eigen::VectorXd desiredRates_;
  Eigen::VectorXd weights_;
  std::vector<int> joints_;
};

}  // namespace redlab
