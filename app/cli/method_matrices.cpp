#include "cli/method_matrices.h"

namespace redlab::cli {
namespace {

void addIfPresent(std::vector<NamedMatrix>& list, std::string title, std::string jsonKey,
                  const Eigen::MatrixXd& matrix) {
  if (matrix.size() > 0)
    list.push_back({std::move(title), std::move(jsonKey), matrix});
}

// sigma as the book prints it in Eq. 2.27: an m x n matrix with the singular values on its
// diagonal.
Eigen::MatrixXd sigmaMatrix(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& singular) {
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(jacobian.rows(), jacobian.cols());
  for (Eigen::Index i = 0; i < singular.size(); ++i)
    sigma(i, i) = singular[i];
  return sigma;
}

Eigen::MatrixXd diagonal(const Eigen::VectorXd& entries) {
  return entries.asDiagonal();
}

void addConfigurationMatrices(std::vector<NamedMatrix>& list, const RatesRequest& request,
                              const Resolution& resolution) {
  const bool hasExtra = request.extra.rows() > 0;
  list.push_back({"W_e", "W_e", diagonal(request.settings.mainWeights)});
  if (hasExtra)
    list.push_back({"W_c", "W_c", diagonal(request.extra.weights)});
  list.push_back({"W_v", "W_v", diagonal(request.settings.dampingWeights)});
  const std::string normal =
      hasExtra ? "J_e^T W_e J_e + J_c^T W_c J_c + W_v" : "J_e^T W_e J_e + W_v";
  addIfPresent(list, normal, "normal_matrix", resolution.normalMatrix);
  addIfPresent(list, "(" + normal + ")^-1", "normal_inverse", resolution.inverse);
}

}  // namespace

std::vector<NamedMatrix> methodMatrices(const RatesRequest& request, const RatesOutcome& outcome) {
  const Resolution& resolution = outcome.resolution;
  std::vector<NamedMatrix> list;
  list.push_back({"J_e", "J_e", outcome.jacobian});
  if (request.extra.rows() > 0)
    list.push_back({"J_c", "J_c", request.extra.jacobian});
  switch (resolution.method) {
    case Method::PseudoInverse:
      addIfPresent(list, "u", "u", resolution.u);
      list.push_back({"sigma", "sigma", sigmaMatrix(outcome.jacobian, resolution.singularValues)});
      addIfPresent(list, "v", "v", resolution.v);
      addIfPresent(list, "J_e^+ = v sigma* u^T", "pseudo_inverse", resolution.inverse);
      break;
    case Method::RowRank:
      addIfPresent(list, "J_e^+ = J_e^T (J_e J_e^T)^-1", "pseudo_inverse", resolution.inverse);
      break;
    case Method::NullSpace:
      addIfPresent(list,
                   request.settings.nullSpaceLambda > 0.0
                       ? "J_e^+ = (J_e^T J_e + lambda^2 I)^-1 J_e^T"
                       : "J_e^+",
                   "pseudo_inverse", resolution.inverse);
      addIfPresent(list, "I - J_e^+ J_e", "projector", resolution.projector);
      break;
    case Method::Augmented:
      addIfPresent(list, "J_a", "J_a", resolution.augmented);
      addIfPresent(list, "J_a^-1", "J_a_inverse", resolution.inverse);
      break;
    case Method::DampedLeastSquares:
      addIfPresent(list, "(J_e^T J_e + lambda^2 I)^-1 J_e^T", "damped_inverse", resolution.inverse);
      break;
    case Method::ConfigurationControl:
      addConfigurationMatrices(list, request, resolution);
      break;
  }
  return list;
}

}  // namespace redlab::cli
