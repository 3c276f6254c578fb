#pragma once
/// \file
/// The `methods` command: the keys --method accepts, with titles and equation numbers.

#include <ostream>

namespace redlab::cli {

/// Writes one line per method (or a JSON array with `json`). Always returns kExitOk.
int runMethodsCommand(bool json, std::ostream& out);

}  // namespace redlab::cli
