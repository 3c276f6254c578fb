#pragma once
/// \file
/// The machine-readable report of `rates --json`: exactly one JSON object.

#include <ostream>

#include "cli/rates_outcome.h"
#include "cli/rates_request.h"

namespace redlab::cli {

/// Writes one JSON object with "method", "status", "message", "qdot", "task_error",
/// "singular_values", "rank", "condition_number" and, where they apply, "extra_error",
/// "determinant", "particular_rate", "homogeneous_rate" and (with --verbose) "matrices".
/// JSON has no infinity or NaN: such numbers are written as null. When the method failed,
/// the rates are null, because the solver's zeros are not an answer.
void writeJsonReport(const RatesRequest& request, const RatesOutcome& outcome, std::ostream& out);

}  // namespace redlab::cli
