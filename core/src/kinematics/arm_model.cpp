#include "redlab/kinematics/arm_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "redlab/text/number_format.h"

namespace redlab {

int ArmModel::revoluteCount() const {
  return static_cast<int>(std::count_if(joints.begin(), joints.end(), [](const Joint& joint) {
    return joint.type == JointType::Revolute;
  }));
}

double ArmModel::totalLength() const {
  double sum = 0.0;
  for (const Joint& joint : joints)
    sum += joint.length;
  return sum;
}

std::string limitsProblem(const JointLimits& limits) {
  if (std::isnan(limits.lower) || std::isnan(limits.upper))
    return "limits must be numbers";
  if (limits.lower == std::numeric_limits<double>::infinity() ||
      limits.upper == -std::numeric_limits<double>::infinity())
    return "limits must leave a range of motion";
  if (limits.lower > limits.upper)
    return "lower limit is greater than upper limit";
  if (!std::isfinite(limits.buffer) || limits.buffer < 0.0)
    return "buffer must be a finite number >= 0";
  // Each buffer is measured inward from its limit (Eq. 2.74); past half the range the two
  // overlap and cover all of it, so the limit task is active at every posture.
  if (limits.twoSided() && limits.buffer > 0.5 * limits.range())
    return "buffer " + formatNumber(limits.buffer) + " is more than half the range " +
           formatNumber(limits.range()) + " (at most " + formatNumber(0.5 * limits.range()) +
           "): the buffers inside the two limits would overlap";
  return {};
}

std::string validateArmModel(const ArmModel& model) {
  if (model.joints.empty())
    return "the arm has no joints";
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    const std::string where = "joint " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(joint.length))
      return where + "length is not a finite number";
    if (joint.length < 0.0)
      return where + "length must not be negative";
    if (joint.limits)
      if (const std::string problem = limitsProblem(*joint.limits); !problem.empty())
        return where + problem;
  }
  return {};
}

ArmModel prrArm(double l2, double l3) {
  ArmModel arm;
  arm.name = "PRR";
  arm.joints = {{JointType::Prismatic, 0.0, {}},
                {JointType::Revolute, l2, {}},
                {JointType::Revolute, l3, {}}};
  return arm;
}

ArmModel rrpArm(double l1, double l2, double l3) {
  ArmModel arm;
  arm.name = "RRP";
  arm.joints = {
      {JointType::Revolute, l1, {}}, {JointType::Revolute, l2, {}}, {JointType::Prismatic, l3, {}}};
  return arm;
}

std::optional<ArmModel> presetArm(const std::string& name) {
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (upper == "PRR")
    return prrArm();
  if (upper == "RRP")
    return rrpArm();
  return std::nullopt;
}

std::vector<std::string> presetArmNames() {
  return {"PRR", "RRP"};
}

}  // namespace redlab
