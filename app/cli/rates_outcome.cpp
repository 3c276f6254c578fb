#include "cli/rates_outcome.h"

#include <cmath>

#include "cli/rate_units.h"
#include "redlab/methods/method_description.h"
#include "redlab/text/number_format.h"

namespace redlab::cli {
namespace {

// One warning naming the fastest joint: it says where the trouble is, and one line is enough
// to send the student to --lambda or another posture.
void warnAboutImplausibleRates(const RatesRequest& request, RatesOutcome& outcome) {
  const Eigen::VectorXd& rates = outcome.resolution.jointRates;
  if (!outcome.resolution.ok() || rates.size() == 0)
    return;
  Eigen::Index fastest = 0;
  const double largest = rates.cwiseAbs().maxCoeff(&fastest);
  if (!(largest > kLargestPlausibleJointRate))
    return;
  const std::vector<std::string> units = jointRateUnits(request.arm);
  const bool damped = methodInfo(request.settings.method).parameter("lambda") != nullptr;
  const std::string remedy =
      damped ? "raise --lambda or move away from it" : "move away from it or use --method dls";
  outcome.warnings.push_back(
      "q" + std::to_string(fastest + 1) + "-dot = " + formatNumber(rates[fastest]) + " " +
      units[static_cast<std::size_t>(fastest)] + " exceeds " +
      formatNumber(kLargestPlausibleJointRate) +
      " in magnitude; the posture is (nearly) singular for this method (smallest singular "
      "value " +
      formatNumber(outcome.analysis.singularValues.size()
                       ? outcome.analysis.singularValues.minCoeff()
                       : 0.0) +
      "): " + remedy);
}

}  // namespace

RatesOutcome solveRates(const RatesRequest& request) {
  RatesOutcome outcome;
  outcome.jacobian = endEffectorJacobian(request.arm, request.q, request.taskSpace);
  outcome.analysis = analyzeJacobian(outcome.jacobian, request.settings.rankTolerance);
  VelocityResolver resolver(request.settings);
  // One call has no previous step: wln counts every |dH/dq| as growing, sns has no dt.
  resolver.beginStep(request.arm, request.q, 0.0);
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
  warnAboutImplausibleRates(request, outcome);
  return outcome;
}

}  // namespace redlab::cli
