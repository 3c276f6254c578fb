#include "redlab/scenario/scenario_group.h"

#include <string>

namespace redlab {
namespace {

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

const std::vector<ScenarioGroup>& scenarioGroups() {
  static const std::vector<ScenarioGroup> groups = {ScenarioGroup::Examples,
                                                    ScenarioGroup::Problems, ScenarioGroup::Compare,
                                                    ScenarioGroup::Paths, ScenarioGroup::Other};
  return groups;
}

const char* scenarioGroupTitle(ScenarioGroup group) {
  switch (group) {
    case ScenarioGroup::Examples:
      return "Book examples";
    case ScenarioGroup::Problems:
      return "Problems";
    case ScenarioGroup::Compare:
      return "Comparisons";
    case ScenarioGroup::Paths:
      return "Paths";
    case ScenarioGroup::Other:
      break;
  }
  return "Other scenes";
}

ScenarioGroup scenarioGroup(const Scenario& scenario) {
  if (startsWith(scenario.name, "example-"))
    return ScenarioGroup::Examples;
  if (startsWith(scenario.name, "problem-"))
    return ScenarioGroup::Problems;
  if (scenario.plan.path.type != PathType::Line)
    return ScenarioGroup::Paths;
  if (!scenario.variants.empty())
    return ScenarioGroup::Compare;
  return ScenarioGroup::Other;
}

}  // namespace redlab
