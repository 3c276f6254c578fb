#pragma once
/// \file
/// What solving a `rates` request produced, shared by the text and the JSON report.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cli/rates_request.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/methods/velocity_resolver.h"

namespace redlab::cli {

/// A joint rate above this magnitude (rad/s for a revolute joint, m/s for a prismatic one) is
/// finite but physically meaningless for a teaching arm: it means a (nearly) singular posture
/// with too little damping, and the report warns instead of presenting it as an answer.
inline constexpr double kLargestPlausibleJointRate = 1e3;

struct RatesOutcome {
  Eigen::MatrixXd jacobian{};  ///< J_e at q.
  /// The method's answer. singularValues and rank are always filled, from `analysis` for a
  /// method that does not compute them itself.
  Resolution resolution{};
  JacobianAnalysis analysis{};  ///< SVD of J_e, for the condition number.
  /// Things the answer deserves a second look for, one line each (joint rates beyond
  /// kLargestPlausibleJointRate).
  std::vector<std::string> warnings{};
};

/// Evaluates J_e at q and resolves the rates with the requested method. A method that fails
/// at this posture is reported in resolution.status, not thrown.
RatesOutcome solveRates(const RatesRequest& request);

}  // namespace redlab::cli
