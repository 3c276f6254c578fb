#include "cli/text_report.h"

#include <string>
#include <vector>

#include "cli/method_matrices.h"
#include "cli/rate_units.h"
#include "redlab/text/matrix_text.h"

namespace redlab::cli {
namespace {

std::string diagonalText(const Eigen::VectorXd& entries) {
  std::string text = "diag(";
  for (Eigen::Index i = 0; i < entries.size(); ++i)
    text += (i == 0 ? "" : ", ") + formatNumber(entries[i]);
  return text + ")";
}

void writeProblem(const RatesRequest& request, std::ostream& out) {
  const int m = taskDimension(request.taskSpace);
  const int n = request.arm.dof();
  const MethodInfo& info = methodInfo(request.settings.method);
  out << "Arm " << request.arm.name << ", task "
      << (request.taskSpace == TaskSpace::Position ? "position" : "pose") << " (m = " << m
      << ", n = " << n << ", r = " << n - m << ")\n";
  out << "Method " << info.key << ": " << info.title << ", " << info.equations << '\n';
  const ResolverSettings& settings = request.settings;
  if (settings.method == Method::DampedLeastSquares)
    out << "lambda = " << formatNumber(settings.lambda) << '\n';
  if (settings.method == Method::NullSpace)
    out << "lambda = " << formatNumber(settings.nullSpaceLambda)
        << (settings.nullSpaceLambda > 0.0 ? " (damped inverse, Eq. 2.96)" : " (exact J_e^+)")
        << '\n';
  if (methodInfo(settings.method).reads(ParameterField::PriorityLambda))
    out << "lambda = " << formatNumber(settings.priorityLambda) << '\n';
  if (settings.method == Method::SelectivelyDamped)
    out << "gamma_max = " << formatNumber(settings.gammaMax) << '\n';
  if (settings.method == Method::SaturationInNullSpace)
    out << "qdot_max = " << formatList(settings.rateBounds) << '\n';
  if (settings.method == Method::ConfigurationControl) {
    out << "W_e = " << diagonalText(settings.mainWeights);
    if (request.extra.rows() > 0)
      out << ", W_c = " << diagonalText(request.extra.weights);
    out << ", W_v = " << diagonalText(settings.dampingWeights) << '\n';
  }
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
  if (resolution.method == Method::NullSpace) {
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

// What the methods beyond the chapter report besides q-dot.
void writeBeyondDiagnosis(const Resolution& resolution, std::ostream& out) {
  switch (resolution.method) {
    case Method::TaskPriority:
      if (resolution.secondaryRows > 0)
        out << "J_c P: rank " << resolution.secondaryRank << " of " << resolution.secondaryRows
            << " rows"
            << (resolution.secondaryRank == resolution.secondaryRows
                    ? " (the secondary task is met)\n"
                    : " (algorithmic singularity: the secondary task is met only in part)\n");
      break;
    case Method::SingularityRobustPriority:
      if (resolution.secondaryRows > 0)
        out << "J_c: rank " << resolution.secondaryRank << " of " << resolution.secondaryRows
            << " rows\n";
      break;
    case Method::WeightedLeastNorm:
      out << "W = " << diagonalText(resolution.jointWeights)
          << ", dH/dq = " << formatList(resolution.limitGradient) << '\n';
      break;
    case Method::SelectivelyDamped:
      out << "gamma_i = " << formatList(resolution.directionBounds) << '\n';
      break;
    case Method::SaturationInNullSpace:
      out << "Task scale s = " << formatNumber(resolution.taskScale)
          << (resolution.taskScale < 1.0 ? " (the task was slowed to respect the bounds)" : "")
          << ", saturated joints: " << jointList(resolution.saturatedJoints) << '\n';
      break;
    default:
      break;
  }
}

void writeJacobianDiagnosis(const RatesOutcome& outcome, std::ostream& out) {
  const Resolution& resolution = outcome.resolution;
  if (resolution.ok())
    writeBeyondDiagnosis(resolution, out);
  if (resolution.method == Method::Augmented)
    out << "det(J_a) = " << formatFixed(resolution.determinant) << '\n';
  out << "J_e: rank " << resolution.rank << ", singular values "
      << formatList(resolution.singularValues) << ", condition number "
      << formatFixed(outcome.analysis.conditionNumber) << '\n';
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
    err << "redundancy-cli: warning: " << warning << '\n';
  if (!resolution.ok())
    err << "redundancy-cli: " << methodInfo(resolution.method).key << " failed at this posture ("
        << toString(resolution.status) << "): " << resolution.message << '\n';
}

}  // namespace redlab::cli
