#include "cli/json_report.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "cli/method_matrices.h"
#include "cli/rate_units.h"

namespace redlab::cli {
namespace {

// Keys keep the order written here, so the answer comes first and the diagnosis after it.
using json = nlohmann::ordered_json;

json number(double value) {
  return std::isfinite(value) ? json(value) : json(nullptr);
}

json vectorJson(const Eigen::VectorXd& values) {
  json list = json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    list.push_back(number(values[i]));
  return list;
}

json matrixJson(const Eigen::MatrixXd& matrix) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
      row.push_back(number(matrix(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

// Rates exist only when the method succeeded.
json ratesOrNull(const Resolution& resolution, const Eigen::VectorXd& values) {
  return resolution.ok() ? vectorJson(values) : json(nullptr);
}

json problemJson(const RatesRequest& request) {
  json problem;
  problem["arm"] = request.arm.name;
  problem["task_space"] = request.taskSpace == TaskSpace::Position ? "position" : "pose";
  problem["q"] = vectorJson(request.q);
  problem["xdot"] = vectorJson(request.taskRate);
  const ResolverSettings& settings = request.settings;
  if (settings.method == Method::DampedLeastSquares)
    problem["lambda"] = number(settings.lambda);
  if (settings.method == Method::NullSpace) {
    problem["lambda"] = number(settings.nullSpaceLambda);
    const int n = request.arm.dof();
    problem["v"] =
        vectorJson(request.secondary.size() ? request.secondary : Eigen::VectorXd::Zero(n).eval());
  }
  if (settings.method == Method::ConfigurationControl) {
    problem["W_e"] = vectorJson(settings.mainWeights);
    problem["W_v"] = vectorJson(settings.dampingWeights);
  }
  if (request.extra.rows() > 0)
    problem["extra"] = {{"name", request.extra.name},
                        {"zdot", vectorJson(request.extra.desiredRate)},
                        {"W_c", vectorJson(request.extra.weights)}};
  return problem;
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
  if (resolution.method == Method::NullSpace) {
    report["particular_rate"] = ratesOrNull(resolution, resolution.particularRate);
    report["homogeneous_rate"] = ratesOrNull(resolution, resolution.homogeneousRate);
  }
  if (resolution.method == Method::Augmented)
    report["determinant"] = number(resolution.determinant);
  report["singular_values"] = vectorJson(resolution.singularValues);
  report["rank"] = resolution.rank;
  report["condition_number"] = number(outcome.analysis.conditionNumber);
  if (request.verbose) {
    json matrices = json::object();
    for (const NamedMatrix& named : methodMatrices(request, outcome))
      matrices[named.jsonKey] = matrixJson(named.matrix);
    report["matrices"] = std::move(matrices);
  }
  out << report.dump(2) << '\n';
}

}  // namespace redlab::cli
