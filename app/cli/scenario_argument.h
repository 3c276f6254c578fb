#pragma once
/// \file
/// A scenario given on the command line by name ("example-2.6") or by path.

#include <string>

#include "redlab/scenario.h"

namespace redlab::cli {

/// Resolves the argument with findScenario() and loads the file. Throws ScenarioError, whose
/// message names the file (and the field and line where known) or lists where a name was
/// looked for.
Scenario loadScenarioArgument(const std::string& nameOrPath);

}  // namespace redlab::cli
