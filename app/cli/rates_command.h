#pragma once
/// \file
/// The `rates` command: resolve the joint rates of one posture with one method.

#include <ostream>

#include "cli/rates_options.h"

namespace redlab::cli {

/// Checks the options, solves and reports (text or JSON). Returns kExitOk, or
/// kExitMethodFailed when the method has no answer at this posture. Throws InputError for bad
/// input, before anything is printed.
int runRatesCommand(const RatesOptions& options, std::ostream& out, std::ostream& err);

}  // namespace redlab::cli
