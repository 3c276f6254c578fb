#pragma once
/// \file
/// Building an arm in the app: the presets a new scene starts from (File > New, the arm
/// editor's preset list) and which of them an arm is, the limits a new or retyped joint gets,
/// and the adaptation of a scene to an edited arm, whose joint count may differ from the one
/// the scene was written for.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/scenario/scenario.h"

namespace redlab {

/// An arm to start from, with limits that keep it away from folding onto itself, a posture
/// inside them and a target it reaches from there.
struct ArmPreset {
  std::string key;    ///< "PRR", "RRP", "3R", "4R", "7R"
  std::string title;  ///< For menus: "7R snake, equal links"
  ArmModel arm;
  Eigen::VectorXd posture;  ///< Inside every limit and outside every buffer.
  Eigen::Vector2d target;   ///< Reached from `posture` by the new scene's method.
};

/// The presets in menu order: PRR (Example 2.1), RRP (Problem 2.1), 3R, 4R and a 7R snake,
/// each with a total reach of 1 to 1.5 m.
const std::vector<ArmPreset>& armPresets();

/// The preset whose joints are those of `arm`: the same types and link lengths in the same
/// order. The limits are left out: they belong to the scene (Example 2.7 limits one joint of
/// the PRR arm of Example 2.1, which is still that arm). nullptr when no preset is.
const ArmPreset* matchingPreset(const ArmModel& arm);

/// The limits a joint of `type` gets when it is added or turned to that type: for R, +-2 rad
/// with a 0.2 rad buffer, short of folding its link back onto the one before; for P, a slide of
/// +-0.5 m with a 0.05 m buffer, about a link's length, as the presets' P joints have.
JointLimits defaultJointLimits(JointType type);

/// One joint turned from R to P or back.
struct JointTypeChange {
  /// The arm with the joint of its new type and that type's default limits (defaultJointLimits()):
  /// its old limits were in rad or m and mean nothing in the other unit.
  ArmModel arm;
  /// The posture clamped into the new limits, as the arm edit clamps it (postureForArm()).
  Eigen::VectorXd posture;
  /// What changed, for the app to say: the joint's new type and limits and, when q_i lay
  /// outside them, where it was clamped to. Empty when the type was already `type`.
  std::string note;
};

/// Turns joint `joint` (0-based) of `arm`, at posture `q`, into a joint of `type`. Throws
/// std::out_of_range when there is no such joint or `q` does not have one entry per joint.
JointTypeChange changeJointType(const ArmModel& arm, const Eigen::VectorXd& q, int joint,
                                JointType type);

/// A new scene on `preset`: position task, damped least squares (lambda = 0.1), the book's
/// plan (T = 10 s, N = 1000, alpha = 2, Euler), the preset's posture and target, no obstacles
/// and no additional tasks. It saves to the scenario format and reads back the same.
Scenario newScenario(const ArmPreset& preset);

/// `q` for `arm`: the entries of joints that still exist are kept, a new joint starts at 0
/// (or at the centre of its range when 0 is outside it), and every entry is clamped into its
/// joint's limits.
Eigen::VectorXd postureForArm(const Eigen::VectorXd& q, const ArmModel& arm);

/// `scenario` with its arm replaced by `arm`: the initial posture follows postureForArm(),
/// and everything sized by the joint count follows the new count (W_v of configuration
/// control, the joint-position task's rates and weights, the null-space method's v, a
/// joint-range cost, the links an obstacle guards; the same in every compare variant). A cost
/// the app derived from the limits is derived again from the new ones. Throws
/// std::invalid_argument naming the joint when `arm` is not valid (validateArmModel()).
Scenario scenarioWithArm(const Scenario& scenario, const ArmModel& arm);

}  // namespace redlab
