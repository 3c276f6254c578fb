#include "cli/rate_units.h"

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

}  // namespace redlab::cli
