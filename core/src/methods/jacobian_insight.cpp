#include "redlab/methods/jacobian_insight.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <limits>
#include "redlab/kinematics/jacobian_analysis.h"

namespace redlab {
namespace {

// Margins around what the gain plot must show, so that markers do not sit on the frame.
constexpr double kSigmaHeadroom = 1.15;
constexpr double kGainHeadroom = 1.25;
// 1/sigma grows without bound near a singularity; beyond 20/sigma_max the plot would show
// nothing but that spike.
constexpr double kLargestGainRatio = 20.0;

// One resolver of method Augmented and its workspace, for det(J_a) along a run.
class DeterminantProbe {
 public:
  DeterminantProbe(const RedundancyProblem& problem, const Environment& environment)
      : problem_(problem), environment_(environment) {
    ResolverSettings settings = problem.settings;
    settings.method = Method::Augmented;
    settings.keepMatrices = false;
    settings.computeSingularValues = false;
    resolver_.setSettings(settings);
    zeroRate_ = Eigen::VectorXd::Zero(taskDimension(problem.space));
  }

  double at(const Eigen::VectorXd& q) {
    try {
      resolveRates(problem_, environment_, resolver_, q, zeroRate_, step_);
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    // Only a square J_a has a determinant; the solver reports 0 for the other shapes.
    if (step_.jacobian.rows() + step_.extra.rows() != step_.jacobian.cols())
      return std::numeric_limits<double>::quiet_NaN();
    return step_.resolution.determinant;
  }

 private:
  const RedundancyProblem& problem_;
  Environment environment_;
  VelocityResolver resolver_;
  RateStep step_;
  Eigen::VectorXd zeroRate_;
};

}  // namespace

double insightLambda(const ResolverSettings& settings) {
  return methodInfo(settings.method).reads(ParameterField::NullSpaceLambda)
             ? settings.nullSpaceLambda
             : settings.lambda;
}

bool methodUsesLambda(const ResolverSettings& settings) {
  // The damping of Eq. 2.47, or the damped inverse of Eq. 2.96 once its lambda is > 0.
  const MethodInfo& info = methodInfo(settings.method);
  return info.reads(ParameterField::Lambda) ||
         (info.reads(ParameterField::NullSpaceLambda) && settings.nullSpaceLambda > 0.0);
}

SingularValueCurves sampleSingularValueMaps(double sigmaMax, double lambda, double exactClip,
                                            int samples) {
  if (!(sigmaMax > 0.0) || !std::isfinite(sigmaMax))
    throw std::invalid_argument("sigmaMax must be a finite number > 0");
  if (!(exactClip > 0.0))
    throw std::invalid_argument("exactClip must be > 0");
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw std::invalid_argument("lambda must be a finite number >= 0");
  if (samples < 2)
    throw std::invalid_argument("samples must be at least 2");

  SingularValueCurves curves;
  std::vector<double>& sigma = curves.sigma;
  sigma.reserve(samples + 2);
  for (int i = 0; i < samples; ++i)
    sigma.push_back(sigmaMax * i / (samples - 1));
  const double leavesPlot = 1.0 / exactClip;
  if (leavesPlot < sigmaMax)
    sigma.push_back(leavesPlot);
  if (lambda > 0.0 && lambda < sigmaMax)
    sigma.push_back(lambda);
  std::sort(sigma.begin(), sigma.end());

  curves.exact.reserve(sigma.size());
  curves.damped.reserve(sigma.size());
  for (double s : sigma) {
    const SingularValueMap map = singularValueMap(s, lambda);
    // The small tolerance keeps the sample at exactly 1/exactClip, whose reciprocal may round
    // a hair above the clip height.
    curves.exact.push_back(map.exact <= exactClip * (1.0 + 1e-12)
                               ? map.exact
                               : std::numeric_limits<double>::quiet_NaN());
    curves.damped.push_back(map.damped);
  }
  return curves;
}

GainPlotRange gainPlotRange(const Eigen::VectorXd& singularValues, double lambda) {
  const double largest = singularValues.size() > 0 ? singularValues.maxCoeff() : 0.0;
  const double smallest = singularValues.size() > 0 ? singularValues.minCoeff() : 0.0;
  // sigma = 0 everywhere (a folded arm of zero length) still needs a drawable axis.
  const double sigmaScale = largest > 0.0 ? largest : std::max(lambda, 1.0);
  GainPlotRange range;
  range.sigmaMax = kSigmaHeadroom * std::max(sigmaScale, 2.0 * lambda);
  const double wanted =
      lambda > 0.0 ? dampedGainBound(lambda)
                   : (smallest > 0.0 ? 1.0 / smallest : std::numeric_limits<double>::infinity());
  const double gain = std::clamp(wanted, 1.0 / sigmaScale, kLargestGainRatio / sigmaScale);
  range.gainMax = kGainHeadroom * gain;
  return range;
}

double augmentedDeterminant(const RedundancyProblem& problem, const Eigen::VectorXd& q,
                            const Environment& environment) {
  DeterminantProbe probe(problem, environment);
  return probe.at(q);
}

std::vector<double> augmentedDeterminants(const RedundancyProblem& problem,
                                          const Eigen::Ref<const Eigen::MatrixXd>& postures,
                                          const Environment& environment) {
  DeterminantProbe probe(problem, environment);
  std::vector<double> values;
  values.reserve(postures.cols());
  for (Eigen::Index k = 0; k < postures.cols(); ++k)
    values.push_back(probe.at(postures.col(k)));
  return values;
}

std::vector<double> augmentedDeterminants(const RedundancyProblem& problem,
                                          const Eigen::Ref<const Eigen::MatrixXd>& postures,
                                          const std::vector<int>& columns,
                                          const Environment& environment) {
  DeterminantProbe probe(problem, environment);
  std::vector<double> values;
  values.reserve(columns.size());
  for (int column : columns) {
    if (column < 0 || column >= postures.cols())
      throw std::out_of_range("augmentedDeterminants: no posture column " + std::to_string(column));
    values.push_back(probe.at(postures.col(column)));
  }
  return values;
}

}  // namespace redlab
