// The "arm" section of a scenario file and what the arm can reach (docs/scenario-format.md).

#include <algorithm>
#include <cmath>
#include <string>

#include "redlab/kinematics/arm_reach.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {
namespace {

// A target counts as out of reach only beyond this margin, so a point exactly at full stretch
// (written with rounded decimals) is still accepted.
constexpr double kReachMargin = 1e-9;

JointLimits readLimits(const Field& field, WarningList& warnings) {
  field.allowOnly({"lower", "upper", "buffer"});
  const auto lower = field.optionalMember("lower");
  const auto upper = field.optionalMember("upper");
  if (!lower && !upper)
    field.fail("give lower, upper or both (null or a missing field means no limit on that side)");
  JointLimits limits;
  limits.lower = lower ? lower->number() : -kInfinity;
  limits.upper = upper ? upper->number() : kInfinity;
  if (limits.lower > limits.upper)
    lower->fail("the lower limit " + formatNumber(limits.lower) + " is above the upper limit " +
                formatNumber(limits.upper));
  if (const auto buffer = field.optionalMember("buffer")) {
    limits.buffer = buffer->number();
    if (limits.buffer < 0.0) {
      // Problem 2.6 prints tau_3 = -0.02 m. A buffer is a width measured inward from each
      // limit, so only its magnitude has a meaning.
      limits.buffer = -limits.buffer;
      warnings.add(buffer->path(), "negative buffer " + formatNumber(-limits.buffer) +
                                       " taken as its magnitude " + formatNumber(limits.buffer) +
                                       " (a buffer is a width inside each limit)");
    }
    // The arm model's own rule (a buffer of at most half a two-sided range), at the field.
    if (const std::string problem = limitsProblem(limits); !problem.empty())
      buffer->fail(problem);
  }
  return limits;
}

Joint readJoint(const Field& field, WarningList& warnings) {
  field.allowOnly({"type", "length", "limits"});
  Joint joint;
  joint.type = readChoice(field.member("type"), scenario_detail::jointTypeNames(), "joint type");
  const Field length = field.member("length");
  joint.length = length.number();
  if (joint.length < 0.0)
    length.fail("a link length cannot be negative, got " + formatNumber(joint.length));
  if (const auto limits = field.optionalMember("limits"))
    joint.limits = readLimits(*limits, warnings);
  return joint;
}

}  // namespace

ArmModel readArm(const Field& field, WarningList& warnings) {
  if (field.json().is_string()) {
    const std::string preset = field.string();
    if (auto arm = presetArm(preset))
      return *arm;
    std::string known;
    for (const std::string& name : presetArmNames())
      known += (known.empty() ? "\"" : ", \"") + name + "\"";
    field.fail("unknown preset arm \"" + printableKey(preset) + "\"; known presets: " + known +
               " (or describe the joints in an object)");
  }
  if (!field.json().is_object())
    field.fail("expected a preset name or an object with \"joints\", got " +
               scenario_detail::describeType(field.json()));
  field.allowOnly({"name", "joints"});
  ArmModel arm;
  arm.name = optionalString(field, "name", "");
  for (const Field& joint : field.member("joints").elements(1, kMaxJoints))
    arm.joints.push_back(readJoint(joint, warnings));
  return arm;
}

std::string reachProblem(const ArmModel& arm, const Eigen::Vector2d& point) {
  const double distance = point.norm();
  const ReachAnnulus reach = reachAnnulus(arm);
  const double farthest = reach.outer;
  if (distance > farthest + kReachMargin)
    return "the point is " + formatNumber(distance) +
           " m from the base, beyond the arm's reach of " + formatNumber(farthest) +
           " m (link lengths plus the prismatic joints' limits)";
  const double nearest = reach.inner;
  if (distance < nearest - kReachMargin)
    return "the point is " + formatNumber(distance) +
           " m from the base, inside the circle of radius " + formatNumber(nearest) +
           " m that this revolute arm cannot fold into";
  return {};
}

void checkReachable(const Field& targetField, const ArmModel& arm, const Eigen::VectorXd& target) {
  const std::string problem = reachProblem(arm, Eigen::Vector2d(target[0], target[1]));
  if (!problem.empty())
    targetField.fail(problem);
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> circleExtremes(const Eigen::Vector2d& centre,
                                                           double radius) {
  const double centreDistance = centre.norm();
  const Eigen::Vector2d towards =
      centreDistance > 0.0 ? Eigen::Vector2d(centre / centreDistance) : Eigen::Vector2d::UnitX();
  return {std::abs(centreDistance - radius) * towards, (centreDistance + radius) * towards};
}

}  // namespace redlab::scenario_detail
