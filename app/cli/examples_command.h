#pragma once
/// \file
/// The `examples` command: the scenarios `run` finds by name.

#include <ostream>

namespace redlab::cli {

/// Lists every scenario file in the search path (listScenarioFiles()) with the name `run`
/// accepts (the file's stem) and its title, as aligned text or, with `json`, an array of
/// {"name", "title", "file"}. A file that does not load is listed with its error ("error"
/// in JSON) instead of a title. Always returns kExitOk.
int runExamplesCommand(bool json, std::ostream& out);

}  // namespace redlab::cli
