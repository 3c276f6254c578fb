#pragma once
/// \file
/// The human-readable report of `rates`, in the book's notation and precision.

#include <ostream>

#include "cli/rates_outcome.h"
#include "cli/rates_request.h"

namespace redlab::cli {

/// Writes the problem, the matrices (with --verbose), q-dot with units and the task errors to
/// `out`. When the method failed, q-dot is not printed (there is none) and the solver's
/// message goes to `err` as one line.
void writeTextReport(const RatesRequest& request, const RatesOutcome& outcome, std::ostream& out,
                     std::ostream& err);

}  // namespace redlab::cli
