#include "cli/scenario_argument.h"

#include <filesystem>
#include <string>
#include <system_error>

#include "cli/input_error.h"
#include "redlab/text/message_text.h"

namespace redlab::cli {

std::string resolveScenarioPath(const std::string& nameOrPath) {
  try {
    return findScenario(nameOrPath);
  } catch (const ScenarioError&) {
    // Asked only after the search failed, so that a shipped scenario "foo" still wins over a
    // directory "foo" in the working directory.
    if (const std::optional<std::string> problem = fileKindProblem(nameOrPath))
      throw ScenarioError(nameOrPath, "", *problem);
    throw;
  }
}

Scenario loadScenarioArgument(const std::string& nameOrPath) {
  // An empty word names no file: say so rather than "no such file" of an empty path.
  if (nameOrPath.empty())
    throw InputError("scenario", "got an empty value; give a name from 'examples' or a .json file");
  // Nor does a word of spaces alone, which the search would print as " : no such scenario".
  if (nameOrPath.find_first_not_of(" \t") == std::string::npos)
    throw InputError("scenario", "got " + quoteTyped(nameOrPath) +
                                     ", only blanks; give a name from 'examples' or a .json file");
  return loadScenarioFile(resolveScenarioPath(nameOrPath));
}

}  // namespace redlab::cli
