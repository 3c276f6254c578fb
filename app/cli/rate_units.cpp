#include "cli/rate_units.h"

namespace redlab::cli {

std::vector<std::string> jointRateUnits(const ArmModel& arm) {
  std::vector<std::string> units;
  for (const Joint& joint : arm.joints)
    units.push_back(joint.type == JointType::Prismatic ? "m/s" : "rad/s");
  return units;
}

std::vector<std::string> taskRateUnits(TaskSpace space) {
  std::vector<std::string> units(2, "m/s");
  if (space == TaskSpace::PositionOrientation)
    units.push_back("rad/s");
  return units;
}

}  // namespace redlab::cli
