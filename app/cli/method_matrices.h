#pragma once
/// \file
/// The matrices `rates --verbose` prints: the core's list of the step (method_matrices.h)
/// without the givens, the rates the report prints anyway and the insight matrices a method
/// does not form, in the order the book derives them.

#include <vector>

#include "cli/rates_outcome.h"
#include "cli/rates_request.h"
#include "redlab/methods/method_matrices.h"

namespace redlab::cli {

/// J_e (and J_c with an additional task), then the weights and matrices of the chosen method:
/// the entries of roles Method and Factor of methodMatrices(). Needs a request with
/// settings.keepMatrices; a matrix the method did not produce (e.g. J_a^-1 of a singular J_a)
/// is left out. Print an entry under its asciiName and as fullMatrix(), keyed by `key` in JSON.
std::vector<LabelledMatrix> verboseMatrices(const RatesRequest& request,
                                            const RatesOutcome& outcome);

}  // namespace redlab::cli
