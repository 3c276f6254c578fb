#pragma once
/// \file
/// What solving a `rates` request produced, shared by the text and the JSON report.

#include <Eigen/Core>

#include "cli/rates_request.h"
#include "redlab/jacobian_analysis.h"
#include "redlab/velocity_resolver.h"

namespace redlab::cli {

struct RatesOutcome {
  Eigen::MatrixXd jacobian{};  ///< J_e at q.
  /// The method's answer. singularValues and rank are always filled, from `analysis` for a
  /// method that does not compute them itself.
  Resolution resolution{};
  JacobianAnalysis analysis{};  ///< SVD of J_e, for the condition number.
};

/// Evaluates J_e at q and resolves the rates with the requested method. A method that fails
/// at this posture is reported in resolution.status, not thrown.
RatesOutcome solveRates(const RatesRequest& request);

}  // namespace redlab::cli
