#include "cli/rate_units.h"

#include "redlab/text/number_format.h"

namespace redlab::cli {

namespace {

std::vector<std::string> perJoint(const ArmModel& arm, const char* prismatic,
                                  const char* revolute) {
  std::vector<std::string> units;
  for (const Joint& joint : arm.joints)
    units.push_back(joint.type == JointType::Prismatic ? prismatic : revolute);
  return units;
}

std::vector<std::string> perTaskCoordinate(TaskSpace space, const char* position,
                                           const char* angle) {
  std::vector<std::string> units(2, position);
  if (space == TaskSpace::PositionOrientation)
    units.push_back(angle);
  return units;
}

}  // namespace

std::vector<std::string> jointRateUnits(const ArmModel& arm) {
  return perJoint(arm, "m/s", "rad/s");
}

std::vector<std::string> taskRateUnits(TaskSpace space) {
  return perTaskCoordinate(space, "m/s", "rad/s");
}

std::vector<std::string> jointPositionUnits(const ArmModel& arm) {
  return perJoint(arm, "m", "rad");
}

std::vector<std::string> taskPositionUnits(TaskSpace space) {
  return perTaskCoordinate(space, "m", "rad");
}

std::string namedValues(const std::string& prefix, const Eigen::VectorXd& values,
                        const std::vector<std::string>& units) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    text += (i == 0 ? "" : ", ") + prefix + std::to_string(i + 1) + " = " + formatFixed(values[i]) +
            " " + units[static_cast<std::size_t>(i)];
  return text;
}

}  // namespace redlab::cli
