#include "cli/rates_outcome.h"

namespace redlab::cli {

RatesOutcome solveRates(const RatesRequest& request) {
  RatesOutcome outcome;
  outcome.jacobian = endEffectorJacobian(request.arm, request.q, request.taskSpace);
  outcome.analysis = analyzeJacobian(outcome.jacobian, request.settings.rankTolerance);
  VelocityResolver resolver(request.settings);
  resolver.resolve(outcome.jacobian, request.taskRate, request.extra, request.secondary,
                   outcome.resolution);

  Resolution& resolution = outcome.resolution;
  if (resolution.singularValues.size() == 0)
    resolution.singularValues = outcome.analysis.singularValues;
  if (resolution.rank < 0)
    resolution.rank = outcome.analysis.rank;
  // The solvers promise finite rates on success; the CLI must never print NaN as an answer,
  // so it checks rather than trusts.
  const bool finite = resolution.jointRates.allFinite() && resolution.taskError.allFinite() &&
                      resolution.extraError.allFinite();
  if (resolution.ok() && !finite) {
    resolution.status = SolveStatus::InvalidInput;
    resolution.message = "the method produced non-finite joint rates";
  }
  return outcome;
}

}  // namespace redlab::cli
