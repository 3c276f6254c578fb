#pragma once
/// \file
/// A scenario given on the command line by name ("example-2.6") or by path.

#include <optional>
#include <string>

#include "redlab/scenario/scenario.h"

namespace redlab::cli {

/// Why `path` names something that exists but cannot be a scenario file ("is a directory",
/// "is not a regular file (a character device)"), or nothing when it is a regular file or does
/// not exist. Uses stat only: a FIFO or a device is never opened, so nothing blocks.
std::optional<std::string> notARegularFile(const std::string& path);

/// findScenario(), except that an existing path that is not a regular file is reported as what
/// it is rather than as "no such file". Throws ScenarioError.
std::string resolveScenarioPath(const std::string& nameOrPath);

/// Resolves the argument with resolveScenarioPath() and loads the file. Throws ScenarioError,
/// whose message names the file (and the field and line where known) or lists where a name was
/// looked for.
Scenario loadScenarioArgument(const std::string& nameOrPath);

}  // namespace redlab::cli
