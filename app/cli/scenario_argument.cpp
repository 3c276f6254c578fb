#include "cli/scenario_argument.h"

namespace redlab::cli {

Scenario loadScenarioArgument(const std::string& nameOrPath) {
  return loadScenarioFile(findScenario(nameOrPath));
}

}  // namespace redlab::cli
