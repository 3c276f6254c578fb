#pragma once
/// \file
/// The matrices --verbose shows for each method, in the order the book derives them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cli/rates_outcome.h"
#include "cli/rates_request.h"

namespace redlab::cli {

struct NamedMatrix {
  std::string title;    ///< As the book writes it, e.g. "J_e^+ = J_e^T (J_e J_e^T)^-1".
  std::string jsonKey;  ///< snake_case key, e.g. "pseudo_inverse".
  Eigen::MatrixXd matrix;
};

/// J_e (and J_c with an additional task), then the matrices of the chosen method. Needs a
/// request with settings.keepMatrices; a matrix the method did not produce (e.g. J_a^-1 of a
/// singular J_a) is left out.
std::vector<NamedMatrix> methodMatrices(const RatesRequest& request, const RatesOutcome& outcome);

}  // namespace redlab::cli
