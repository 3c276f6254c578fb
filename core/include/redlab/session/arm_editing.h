#pragma once
/// \file
/// Building an arm in the app: the presets a new scene starts from (File > New, the arm
/// editor's preset list) and the adaptation of a scene to an edited arm, whose joint count may
/// differ from the one the scene was written for.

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
