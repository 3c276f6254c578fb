#include "cli/text_report.h"

#include <cmath>
#include <string>
#include <vector>

#include "cli/method_matrices.h"
#include "cli/rate_units.h"
#include "redlab/methods/method_description.h"
#include "redlab/text/matrix_text.h"
#include "redlab/text/message_text.h"

namespace redlab::cli {
namespace {

std::string diagonalText(const Eigen::VectorXd& entries) {
  std::string text = "diag(";
  for (Eigen::Index i = 0; i < entries.size(); ++i)
    text += (i == 0 ? "" : ", ") + formatNumber(entries[i]);
  return text + ")";
}

// The parameters the method reads, by their report keys: a scalar on a line of its own, the
// weight matrices of Eq. 2.59 on one line, and v not at all (the rates show what it did).
void writeParameters(const RatesRequest& request, const MethodInfo& info, std::ostream& out) {
  const ResolverSettings& settings = request.settings;
  std::string weights;
  for (const MethodParameter& parameter : info.parameters) {
    const std::string key = parameter.reportKey;
    switch (parameter.field) {
      case ParameterField::Lambda:
      case ParameterField::PriorityLambda:
      case ParameterField::GammaMax:
        out << key << " = " << formatNumber(scalarParameter(settings, parameter.field)) << '\n';
        break;
      case ParameterField::NullSpaceLambda:
        out << key << " = " << formatNumber(settings.nullSpaceLambda)
            << (settings.nullSpaceLambda > 0.0 ? " (damped inverse, Eq. 2.96)" : " (exact J_e^+)")
            << '\n';
        break;
      case ParameterField::RateBounds:
        out << key << " = " << formatList(settings.rateBounds) << '\n';
        break;
      case ParameterField::MainWeights:
      case ParameterField::DampingWeights:
        weights += (weights.empty() ? "" : ", ") + key + " = " +
                   diagonalText(listParameter(settings, parameter.field));
        break;
      case ParameterField::TaskWeights:
        if (request.extra.rows() > 0)
          weights +=
              (weights.empty() ? "" : ", ") + key + " = " + diagonalText(request.extra.weights);
        break;
      case ParameterField::SecondaryVector:
        break;
    }
  }
  if (!weights.empty())
    out << weights << '\n';
}

void writeProblem(const RatesRequest& request, std::ostream& out) {
  const int m = taskDimension(request.taskSpace);
  const int n = request.arm.dof();
  const MethodInfo& info = methodInfo(request.settings.method);
  out << "Arm " << request.arm.name << ", task "
      << (request.taskSpace == TaskSpace::Position ? "position" : "pose") << " (m = " << m
      << ", n = " << n << ", r = " << n - m << ")\n";
  out << "Method " << info.key << ": " << info.title << ", " << info.equations << '\n';
  writeParameters(request, info, out);
  if (request.extra.rows() > 0)
    out << "Additional task: " << request.extra.name
        << ", z-dot^d = " << formatList(request.extra.desiredRate) << '\n';
}

std::vector<std::string> extraTaskUnits(const RatesRequest& request) {
  if (request.extra.name == "orientation")
    return {"rad/s"};
  return jointRateUnits(request.arm);
}

void writeRates(const RatesRequest& request, const Resolution& resolution, std::ostream& out) {
  const std::vector<std::string> jointUnits = jointRateUnits(request.arm);
  out << "q-dot:\n";
  writeNumberedVector(out, "q", "-dot", resolution.jointRates, jointUnits);
  out << "Task error e = J_e q-dot - x-dot:\n";
  writeNumberedVector(out, "e", "", resolution.taskError, taskRateUnits(request.taskSpace));
  if (resolution.extraError.size() > 0) {
    out << "Additional task error e_c = J_c q-dot - z-dot (" << request.extra.name << "):\n";
    writeNumberedVector(out, "ec", "", resolution.extraError, extraTaskUnits(request));
  }
  if (methodInfo(resolution.method).reports(MethodDiagnostic::RateSplit)) {
    out << "Particular rate q-dot_p = J_e^+ x-dot:\n";
    writeNumberedVector(out, "qp", "-dot", resolution.particularRate, jointUnits);
    out << "Homogeneous rate q-dot_N = (I - J_e^+ J_e) v:\n";
    writeNumberedVector(out, "qN", "-dot", resolution.homogeneousRate, jointUnits);
  }
}

std::string jointList(const std::vector<int>& joints) {
  std::string text;
  for (int joint : joints)
    text += (text.empty() ? "" : ", ") + std::to_string(joint + 1);
  return text.empty() ? "none" : text;
}

// What a method reports besides q-dot, once it has succeeded; the rate split of Eq. 2.19 is
// written with the rates and det(J_a) with the Jacobian's diagnosis.
void writeSolvedDiagnosis(const Resolution& resolution, MethodDiagnostic diagnostic,
                          std::ostream& out) {
  switch (diagnostic) {
    case MethodDiagnostic::ProjectedSecondaryRank:
      if (resolution.secondaryRows > 0)
        out << "J_c P: rank " << resolution.secondaryRank << " of " << resolution.secondaryRows
            << " rows"
            << (resolution.secondaryRank == resolution.secondaryRows
                    ? " (the secondary task is met)\n"
                    : " (algorithmic singularity: the secondary task is met only in part)\n");
      break;
    case MethodDiagnostic::SecondaryRank:
      if (resolution.secondaryRows > 0)
        out << "J_c: rank " << resolution.secondaryRank << " of " << resolution.secondaryRows
            << " rows\n";
      break;
    case MethodDiagnostic::LimitWeights:
      out << "W = " << diagonalText(resolution.jointWeights)
          << ", dH/dq = " << formatList(resolution.limitGradient) << '\n';
      break;
    case MethodDiagnostic::DirectionBounds:
      out << "gamma_i = " << formatList(resolution.directionBounds) << '\n';
      break;
    case MethodDiagnostic::Saturation:
      out << "Task scale s = " << formatNumber(resolution.taskScale)
          << (resolution.taskScale < 1.0 ? " (the task was slowed to respect the bounds)" : "")
          << ", saturated joints: " << jointList(resolution.saturatedJoints) << '\n';
      break;
    case MethodDiagnostic::RateSplit:
    case MethodDiagnostic::AugmentedDeterminant:
      break;
  }
}

void writeJacobianDiagnosis(const RatesOutcome& outcome, std::ostream& out) {
  const Resolution& resolution = outcome.resolution;
  const MethodInfo& info = methodInfo(resolution.method);
  for (MethodDiagnostic diagnostic : info.diagnostics)
    if (resolution.ok())
      writeSolvedDiagnosis(resolution, diagnostic, out);
  if (info.reports(MethodDiagnostic::AugmentedDeterminant))
    out << "det(J_a) = " << formatFixed(resolution.determinant) << '\n';
  // Rank-deficient J_e has no finite condition number: "undefined", where --json has null.
  const double conditionNumber = outcome.analysis.conditionNumber;
  out << "J_e: rank " << resolution.rank << ", singular values "
      << formatList(resolution.singularValues) << ", condition number "
      << formatFixed(conditionNumber)
      << (std::isfinite(conditionNumber) ? "" : " (J_e is rank-deficient)") << '\n';
}

}  // namespace

void writeTextReport(const RatesRequest& request, const RatesOutcome& outcome, std::ostream& out,
                     std::ostream& err) {
  writeProblem(request, out);
  if (request.verbose)
    for (const LabelledMatrix& matrix : verboseMatrices(request, outcome))
      writeMatrix(out, matrix.asciiName, fullMatrix(matrix));
  const Resolution& resolution = outcome.resolution;
  if (resolution.ok())
    writeRates(request, resolution, out);
  writeJacobianDiagnosis(outcome, out);
  for (const std::string& warning : outcome.warnings)
    err << "redundancy-cli: warning: " << singleLine(warning) << '\n';
  if (!resolution.ok())
    err << "redundancy-cli: " << methodInfo(resolution.method).key << " failed at this posture ("
        << toString(resolution.status) << "): " << singleLine(resolution.message) << '\n';
}

}  // namespace redlab::cli
