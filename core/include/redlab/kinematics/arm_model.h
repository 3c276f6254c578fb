#pragma once
/// \file
/// The description of a planar serial arm: joint types, link lengths and optional limits.
/// It holds no per-step state; postures (q) are passed to the kinematics functions alongside it.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace redlab {

/// The two joint kinds of a planar chain.
enum class JointType { Revolute, Prismatic };

/// Closed range [lower, upper] of a joint variable (rad for revolute, m for prismatic) and the
/// width of the activation buffer inside each limit (tau_i of Eq. 2.74). A one-sided limit uses
/// -infinity or +infinity for the missing side (Example 2.7 gives only q2max).
struct JointLimits {
  double lower{0.0};
  double upper{0.0};
  double buffer{0.0};

  /// Centre q_c and width Delta q of the range (Eq. 2.85); meaningful for two-sided limits.
  double centre() const { return 0.5 * (lower + upper); }
  double range() const { return upper - lower; }
  /// Both sides finite; inline, as the weights of `wln` ask it of every joint at every step.
  bool twoSided() const { return std::isfinite(lower) && std::isfinite(upper); }
};

/// One joint of the chain and the link that follows it.
///
/// A revolute joint rotates the running frame by q_i and then advances `length` along the
/// new x axis. A prismatic joint advances `length + q_i` along the current x axis.
struct Joint {
  JointType type{JointType::Revolute};
  double length{0.0};
  std::optional<JointLimits> limits{};
};

/// A planar serial chain with its base at the world origin, first axis along world x.
struct ArmModel {
  std::string name{};
  std::vector<Joint> joints{};

  /// Number of joint variables n.
  int dof() const { return static_cast<int>(joints.size()); }
  /// Number of revolute joints (they alone change the end-effector orientation).
  int revoluteCount() const;
  /// Sum of the fixed link lengths, an upper bound on the reach for revolute-only arms.
  double totalLength() const;
};

/// What is wrong with one joint's limits: NaN, lower > upper, lower at +infinity or upper at
/// -infinity, a buffer that is not a finite number >= 0, or, for two-sided limits, a buffer
/// of more than half the range (the two buffers would overlap and cover all of it). Empty when
/// they are fine. The scenario reader, the CLI and the app's arm edits all check through here.
std::string limitsProblem(const JointLimits& limits);

/// Checks lengths (finite, non-negative) and each joint's limitsProblem().
/// Returns an empty string when the model is valid, else a sentence naming the joint and the fault.
std::string validateArmModel(const ArmModel& model);

/// The Prismatic-Revolute-Revolute arm of Example 2.1: P with l1 = 0, then R 0.5 m, R 0.5 m.
/// Its tip is x1 = q1 + l2 cos q2 + l3 cos(q2 + q3), x2 = l2 sin q2 + l3 sin(q2 + q3)
/// (Eq. 2.8-2.9).
ArmModel prrArm(double l2 = 0.5, double l3 = 0.5);

/// The Revolute-Revolute-Prismatic arm of Problem 2.1 (l1 = 1.0, l2 = 0.5, l3 = 0.5 by default).
/// The seed lost Fig. 2.16; the project reads the arm as
/// tip = l1 u(q1) + (l2 + l3 + q3) u(q1 + q2), u(a) = [cos a, sin a]: the prismatic joint slides
/// along link 2, so it is modelled as R(l1), R(l2), P(l3) in this chain convention.
ArmModel rrpArm(double l1 = 1.0, double l2 = 0.5, double l3 = 0.5);

/// Looks up a preset by name ("PRR" or "RRP", case-insensitive). Empty when unknown.
std::optional<ArmModel> presetArm(const std::string& name);

/// Names of the presets presetArm() knows.
std::vector<std::string> presetArmNames();

}  // namespace redlab
