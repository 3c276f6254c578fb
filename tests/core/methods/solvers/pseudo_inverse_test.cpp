// The SVD pseudo-inverse solver (Eq. 2.15-2.17) on random arms and matrices of every rank:
// q-dot = J^+ x-dot evaluated independently, exactness at full rank, the minimum-norm
// least-squares rate at a singularity, its kept matrices and a caller's rank tolerance.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::allCases;
using checks::describe;
using checks::identity;
using checks::JacobianCase;
using checks::regularCases;
using checks::scaleOf;
using checks::singularCases;
using samples::matricesNear;
using samples::maxAbs;
using samples::PostureSample;
using samples::randomVector;

TEST(PseudoInverseSolver, RatesArePseudoInverseTimesTaskRateAtAnyRank) {
  std::mt19937 rng(1);
  const std::vector<JacobianCase> all = allCases();
  PseudoInverseSolver solver;
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const JacobianAnalysis analysis = analyzeJacobian(j);
    const Eigen::VectorXd expected = pseudoInverseFromAnalysis(analysis) * xdot;
    const PseudoInverseResult result = solver.solve(j, xdot);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-10 * scaleOf(expected)));
    EXPECT_EQ(result.rank, sample.rank);
    EXPECT_EQ(result.metSingularity, sample.rank < j.rows());
    EXPECT_TRUE(matricesNear(result.singularValues, analysis.singularValues, 1e-12));
    EXPECT_TRUE(matricesNear(result.taskError, j * result.jointRates - xdot, 1e-12));
  }
}

TEST(PseudoInverseSolver, MeetsTheTaskExactlyAtFullRank) {
  std::mt19937 rng(2);
  PseudoInverseSolver solver;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const PseudoInverseResult result = solver.solve(j, xdot);
    EXPECT_TRUE(matricesNear(j * result.jointRates, xdot, 1e-10));
    EXPECT_LE(maxAbs(result.taskError), 1e-10);
  }
}

TEST(PseudoInverseSolver, AtASingularityGivesTheMinimumNormLeastSquaresRate) {
  std::mt19937 rng(3);
  PseudoInverseSolver solver;
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const JacobianAnalysis analysis = analyzeJacobian(j);
    const PseudoInverseResult result = solver.solve(j, xdot);
    // J q-dot is the projection of x-dot onto R(J), and q-dot has no null-space part.
    const Eigen::MatrixXd& range = analysis.rangeBasis;
    EXPECT_TRUE(matricesNear(j * result.jointRates, range * (range.transpose() * xdot), 1e-10));
    EXPECT_LE(maxAbs(analysis.nullSpaceBasis.transpose() * result.jointRates),
              1e-10 * scaleOf(result.jointRates));
  }
}

TEST(PseudoInverseSolver, KeptMatricesAreTheSvdFactorsAndThePseudoInverse) {
  PseudoInverseOptions options;
  options.keepMatrices = true;
  PseudoInverseSolver solver(options);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const PseudoInverseResult result = solver.solve(j, Eigen::VectorXd::Ones(j.rows()));
    const Eigen::MatrixXd expected = pseudoInverseFromAnalysis(analyzeJacobian(j));
    EXPECT_TRUE(matricesNear(result.pseudoInverse, expected, 1e-10 * scaleOf(expected)));
    ASSERT_EQ(result.u.rows(), j.rows());
    ASSERT_EQ(result.u.cols(), j.rows());
    ASSERT_EQ(result.v.rows(), j.cols());
    ASSERT_EQ(result.v.cols(), j.cols());
    EXPECT_TRUE(matricesNear(result.v.transpose() * result.v, identity(j.cols()), 1e-12));
  }
}

TEST(PseudoInverseSolver, AGivenRankToleranceDropsTheDirectionsBelowIt) {
  std::mt19937 rng(33);
  for (const PostureSample& sample : samples::regularSamples(TaskSpace::PositionOrientation)) {
    SCOPED_TRACE(sample.label);
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd sigma = analyzeJacobian(j).singularValues;
    PseudoInverseOptions options;
    options.rankTolerance = std::sqrt(sigma[1] * sigma[2]);  // between sigma_2 and sigma_3
    const Eigen::VectorXd xdot = randomVector(rng, 3);
    const PseudoInverseResult result = PseudoInverseSolver(options).solve(j, xdot);
    const Eigen::VectorXd expected =
        pseudoInverseFromAnalysis(analyzeJacobian(j, options.rankTolerance)) * xdot;
    EXPECT_EQ(result.rank, 2);
    EXPECT_TRUE(result.metSingularity);
    EXPECT_EQ(result.tolerance, options.rankTolerance);
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-10 * scaleOf(expected)));
  }
}

}  // namespace
}  // namespace redlab
