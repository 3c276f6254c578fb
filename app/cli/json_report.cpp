#include "cli/json_report.h"

#include "cli/json_numbers.h"
#include "cli/json_text.h"
#include "cli/method_matrices.h"
#include "cli/rate_units.h"
#include "redlab/methods/method_description.h"

namespace redlab::cli {
namespace {

// Keys keep the order written here, so the answer comes first and the diagnosis after it.
using json = OrderedJson;

// Rates exist only when the method succeeded.
json ratesOrNull(const Resolution& resolution, const Eigen::VectorXd& values) {
  return resolution.ok() ? jsonVector(values) : json(nullptr);
}

json problemJson(const RatesRequest& request) {
  json problem;
  problem["arm"] = request.arm.name;
  problem["task_space"] = request.taskSpace == TaskSpace::Position ? "position" : "pose";
  problem["q"] = jsonVector(request.q);
  problem["xdot"] = jsonVector(request.taskRate);
  const ResolverSettings& settings = request.settings;
  // The parameters the method reads, by their report keys; W_c goes with the task, below.
  for (const MethodParameter& parameter : methodInfo(settings.method).parameters) {
    const char* key = parameter.reportKey;
    if (parameter.size == ParameterSize::Scalar)
      problem[key] = jsonNumber(scalarParameter(settings, parameter.field));
    else if (parameter.field == ParameterField::SecondaryVector)
      problem[key] =
          jsonVector(request.secondary.size() ? request.secondary
                                              : Eigen::VectorXd::Zero(request.arm.dof()).eval());
    else if (parameter.field != ParameterField::TaskWeights)
      problem[key] = jsonVector(listParameter(settings, parameter.field));
  }
  if (request.extra.rows() > 0)
    problem["extra"] = {{"name", request.extra.name},
                        {"zdot", jsonVector(request.extra.desiredRate)},
                        {"W_c", jsonVector(request.extra.weights)}};
  return problem;
}

// What a method reports besides q-dot; joints count from 1 as printed.
void addDiagnosis(const Resolution& resolution, MethodDiagnostic diagnostic, json& report) {
  const bool ok = resolution.ok();
  switch (diagnostic) {
    case MethodDiagnostic::RateSplit:
      report["particular_rate"] = ratesOrNull(resolution, resolution.particularRate);
      report["homogeneous_rate"] = ratesOrNull(resolution, resolution.homogeneousRate);
      break;
    case MethodDiagnostic::AugmentedDeterminant:
      report["determinant"] = jsonNumber(resolution.determinant);
      break;
    case MethodDiagnostic::ProjectedSecondaryRank:
    case MethodDiagnostic::SecondaryRank:
      report["secondary_rows"] = resolution.secondaryRows;
      report["secondary_rank"] = ok ? json(resolution.secondaryRank) : json(nullptr);
      break;
    case MethodDiagnostic::LimitWeights:
      report["weights"] = ratesOrNull(resolution, resolution.jointWeights);
      report["limit_gradient"] = ratesOrNull(resolution, resolution.limitGradient);
      break;
    case MethodDiagnostic::DirectionBounds:
      report["direction_bounds"] = ratesOrNull(resolution, resolution.directionBounds);
      break;
    case MethodDiagnostic::Saturation: {
      report["task_scale"] = ok ? jsonNumber(resolution.taskScale) : json(nullptr);
      json saturated = json::array();
      for (int joint : resolution.saturatedJoints)
        saturated.push_back(joint + 1);
      report["saturated_joints"] = std::move(saturated);
      report["qdot_lower"] = ratesOrNull(resolution, resolution.rateLower);
      report["qdot_upper"] = ratesOrNull(resolution, resolution.rateUpper);
      break;
    }
  }
}

}  // namespace

void writeJsonReport(const RatesRequest& request, const RatesOutcome& outcome, std::ostream& out) {
  const Resolution& resolution = outcome.resolution;
  const MethodInfo& info = methodInfo(resolution.method);
  json report;
  report["method"] = info.key;
  report["method_title"] = info.title;
  report["equations"] = info.equations;
  report["problem"] = problemJson(request);
  report["status"] = toString(resolution.status);
  report["message"] = resolution.message;
  report["qdot"] = ratesOrNull(resolution, resolution.jointRates);
  report["qdot_units"] = jointRateUnits(request.arm);
  report["task_error"] = ratesOrNull(resolution, resolution.taskError);
  if (request.extra.rows() > 0)
    report["extra_error"] = ratesOrNull(resolution, resolution.extraError);
  for (MethodDiagnostic diagnostic : info.diagnostics)
    addDiagnosis(resolution, diagnostic, report);
  report["singular_values"] = jsonVector(resolution.singularValues);
  report["rank"] = resolution.rank;
  report["condition_number"] = jsonNumber(outcome.analysis.conditionNumber);
  // Always present, so a script reads one schema whether or not there is something to say.
  report["warnings"] = outcome.warnings;
  if (request.verbose) {
    json matrices = json::object();
    for (const LabelledMatrix& matrix : verboseMatrices(request, outcome))
      matrices[matrix.key] = jsonMatrix(fullMatrix(matrix));
    report["matrices"] = std::move(matrices);
  }
  out << jsonText(report);
}

}  // namespace redlab::cli
