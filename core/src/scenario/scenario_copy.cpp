#include "redlab/scenario/scenario_copy.h"

#include <string>

#include "scenario/scenario_names.h"

namespace redlab {
namespace {

bool sameLimits(const std::optional<JointLimits>& a, const std::optional<JointLimits>& b) {
  if (a.has_value() != b.has_value())
    return false;
  return !a || (a->lower == b->lower && a->upper == b->upper && a->buffer == b->buffer);
}

// The arm as the kinematics see it; its name is what is being decided.
bool sameJoints(const ArmModel& a, const ArmModel& b) {
  if (a.dof() != b.dof())
    return false;
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const Joint& x = a.joints[i];
    const Joint& y = b.joints[i];
    if (x.type != y.type || x.length != y.length || !sameLimits(x.limits, y.limits))
      return false;
  }
  return true;
}

}  // namespace

std::string scenarioNameForFile(const std::string& fileStem) {
  std::string name;
  bool replaced = false;  // the last character is a dash that stands for others
  for (const char c : fileStem) {
    if (scenario_detail::isNameCharacter(c)) {
      name += c;
      replaced = false;
    } else if (!replaced) {
      name += '-';  // a space, or all the bytes of a non-ASCII letter, make one dash
      replaced = true;
    }
  }
  if (replaced)
    name.pop_back();
  // A leading '.' would make a hidden file; a leading '-' reads as an option on a command line.
  const std::size_t first = name.find_first_not_of(".-");
  name = first == std::string::npos ? std::string() : name.substr(first);
  if (name.size() > scenario_detail::kMaxNameLength)
    name.resize(scenario_detail::kMaxNameLength);
  return name.empty() ? std::string("scene") : name;
}

std::string customArmName(int joints) {
  return "custom " + std::to_string(joints) + "-joint arm";
}

Scenario copyOfExample(const Scenario& scene, const Scenario& example,
                       const std::string& fileStem) {
  Scenario copy = scene;
  copy.name = scenarioNameForFile(fileStem);
  copy.title = copy.name + " (based on " + example.title + ")";
  ArmModel& arm = copy.problem.model;
  if (!sameJoints(arm, example.problem.model))
    arm.name = customArmName(arm.dof());
  return copy;
}

}  // namespace redlab
