#pragma once
/// \file
/// The numbers behind the SVD panel, kept Qt-free so that they are tested without widgets:
/// samples of the two singular-value maps of Eq. 2.48 for a plot, and det(J_a) of the
/// augmented Jacobian (Eq. 2.35) at one posture or along a run, whose zero crossings are the
/// algorithmic singularities of Sec. 2.2.1.2. The manipulability of J_e is the core's
/// (manipulability.h).

#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/manipulability.h"
#include "redlab/methods/redundancy_problem.h"

namespace redlab {

/// The lambda of Eq. 2.48 that belongs to the settings: nullSpaceLambda for the null-space
/// method (its damped inverse, Eq. 2.96), else lambda of damped least squares.
double insightLambda(const ResolverSettings& settings);

/// True when the method applies `insightLambda()` to J_e (damped least squares, or the
/// null-space method with lambda > 0); for the others the damped curve is a comparison.
bool methodUsesLambda(const ResolverSettings& settings);

/// Both maps of Eq. 2.48 sampled for a plot: exact[i] = 1/sigma[i] and
/// damped[i] = sigma[i] / (sigma[i]^2 + lambda^2), sigma ascending.
struct SingularValueCurves {
  std::vector<double> sigma{};
  std::vector<double> exact{};  ///< NaN above the clip height, so a plot breaks the curve.
  std::vector<double> damped{};
};

/// Samples Eq. 2.48 at `samples` (>= 2) evenly spaced sigma in [0, sigmaMax], plus the
/// sigma = 1/exactClip where the exact curve leaves the plot and sigma = lambda where the damped
/// one peaks, so neither is cut short between two samples. Exact values above `exactClip`
/// are NaN. Throws std::invalid_argument for sigmaMax <= 0, exactClip <= 0 or lambda < 0.
SingularValueCurves sampleSingularValueMaps(double sigmaMax, double lambda, double exactClip,
                                            int samples);

/// Axis ranges for a plot of Eq. 2.48 that shows every current singular value and, for
/// lambda > 0, the damped peak 1/(2 lambda) at sigma = lambda, without letting 1/sigma near a
/// singularity squash the picture: the gain axis ends at most 20/sigma_max.
struct GainPlotRange {
  double sigmaMax{1.0};  ///< Right end of the sigma axis.
  double gainMax{1.0};   ///< Top of the gain axis, also the clip height of 1/sigma.
};
GainPlotRange gainPlotRange(const Eigen::VectorXd& singularValues, double lambda);

/// det(J_a) of J_a = [J_e; J_c] (Eq. 2.35) at posture q, with the problem's additional tasks
/// stacked as the augmented method stacks them. NaN when the tasks do not have exactly
/// n - m rows, so that J_a is not square. Obstacle rows count as the `environment` has them.
double augmentedDeterminant(const RedundancyProblem& problem, const Eigen::VectorXd& q,
                            const Environment& environment = {});

/// det(J_a) at every column of `postures` (n x steps, e.g. TrajectoryHistory::q), with one
/// resolver of method Augmented reused along the run.
std::vector<double> augmentedDeterminants(const RedundancyProblem& problem,
                                          const Eigen::Ref<const Eigen::MatrixXd>& postures,
                                          const Environment& environment = {});

/// det(J_a) at the columns `columns` of `postures` only, in that order (a plot of a long run
/// needs no more postures than it has pixels). Throws std::out_of_range for a column that
/// `postures` does not have.
std::vector<double> augmentedDeterminants(const RedundancyProblem& problem,
                                          const Eigen::Ref<const Eigen::MatrixXd>& postures,
                                          const std::vector<int>& columns,
                                          const Environment& environment = {});

}  // namespace redlab
