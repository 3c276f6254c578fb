#pragma once
/// \file
/// A scenario given on the command line by name ("example-2.6") or by path.

#include <optional>
#include <string>

#include "redlab/scenario/scenario.h"

namespace redlab::cli {

/// findScenario(), except that an existing path that is not a regular file is reported as what
/// it is (fileKindProblem()) rather than as "no such file". Throws ScenarioError.
std::string resolveScenarioPath(const std::string& nameOrPath);

/// Resolves the argument with resolveScenarioPath() and loads the file. Throws ScenarioError,
/// whose message names the file (and the field and line where known) or lists where a name was
/// looked for.
Scenario loadScenarioArgument(const std::string& nameOrPath);

}  // namespace redlab::cli
