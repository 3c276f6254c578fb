// The null-space projection solver (Eq. 2.19-2.21, and the damped variant of Eq. 2.94-2.97):
// the homogeneous rate does not move the end effector, the exact projector's properties, the
// damped formula evaluated independently, and its input checks.

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::allCases;
using checks::dampedInverse;
using checks::describe;
using checks::failedWithZeros;
using checks::identity;
using checks::JacobianCase;
using checks::kNaN;
using checks::regularCases;
using checks::scaleOf;
using samples::matricesNear;
using samples::maxAbs;
using samples::randomVector;

TEST(NullSpaceProjectionSolver, ExactHomogeneousRateDoesNotMoveTheEndEffector) {
  std::mt19937 rng(6);
  const std::vector<JacobianCase> all = allCases();
  NullSpaceProjectionSolver solver;
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const int n = static_cast<int>(j.cols());
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const Eigen::VectorXd v = randomVector(rng, n, -3.0, 3.0);
    const NullSpaceProjectionResult result = solver.solve(j, xdot, v);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LE(maxAbs(j * result.homogeneousRate), 1e-10 * scaleOf(j) * scaleOf(v));
    const Eigen::MatrixXd pinv = pseudoInverseFromAnalysis(analyzeJacobian(j));
    EXPECT_TRUE(matricesNear(result.particularRate, pinv * xdot, 1e-10 * scaleOf(pinv * xdot)));
    EXPECT_TRUE(
        matricesNear(result.homogeneousRate, (identity(n) - pinv * j) * v, 1e-10 * scaleOf(v)));
    EXPECT_TRUE(
        matricesNear(result.jointRates, result.particularRate + result.homogeneousRate, 1e-14));
  }
}

TEST(NullSpaceProjectionSolver, ExactProjectorIsASymmetricIdempotentAnnihilatorOfJ) {
  NullSpaceProjectionOptions options;
  options.keepMatrices = true;
  NullSpaceProjectionSolver solver(options);
  const std::vector<JacobianCase> all = allCases();
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::Index n = j.cols();
    const NullSpaceProjectionResult result =
        solver.solve(j, Eigen::VectorXd::Zero(j.rows()), Eigen::VectorXd::Ones(n));
    const Eigen::MatrixXd& projector = result.projector;
    ASSERT_EQ(projector.rows(), n);
    ASSERT_EQ(projector.cols(), n);
    EXPECT_LE(maxAbs(j * projector), 1e-10 * scaleOf(j)) << "J N = 0";
    EXPECT_TRUE(matricesNear(projector * projector, projector, 1e-10)) << "N^2 = N";
    EXPECT_TRUE(matricesNear(projector.transpose(), projector, 1e-10)) << "N^T = N";
    // Its trace is the null-space dimension n - rank.
    EXPECT_NEAR(projector.trace(), static_cast<double>(n - sample.rank), 1e-9);
  }
}

TEST(NullSpaceProjectionSolver, DampedVariantIsEq2_97) {
  std::mt19937 rng(7);
  const std::vector<JacobianCase> all = allCases();
  for (double lambda : {0.01, 0.1, 0.5}) {
    NullSpaceProjectionOptions options;
    options.lambda = lambda;
    options.keepMatrices = true;
    NullSpaceProjectionSolver solver(options);
    for (const JacobianCase& sample : all) {
      SCOPED_TRACE(describe(sample) + ", lambda " + std::to_string(lambda));
      const Eigen::MatrixXd j = sample.jacobian();
      const Eigen::Index n = j.cols();
      const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
      const Eigen::VectorXd v = randomVector(rng, static_cast<int>(n));
      const Eigen::MatrixXd inverse = dampedInverse(j, lambda);
      const Eigen::VectorXd expected = inverse * xdot + (identity(n) - inverse * j) * v;
      const NullSpaceProjectionResult result = solver.solve(j, xdot, v);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-9 * scaleOf(expected)));
      EXPECT_TRUE(matricesNear(result.particularRate, inverse * xdot, 1e-9 * scaleOf(expected)));
      EXPECT_TRUE(matricesNear(result.pseudoInverse, inverse, 1e-9 * scaleOf(inverse)));
      EXPECT_TRUE(matricesNear(result.projector, identity(n) - inverse * j, 1e-9));
    }
  }
}

TEST(NullSpaceProjectionSolver, ZeroSecondaryVectorGivesThePseudoInverseSolution) {
  std::mt19937 rng(8);
  NullSpaceProjectionSolver solver;
  PseudoInverseSolver pinv;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const NullSpaceProjectionResult result = solver.solve(j, xdot, Eigen::VectorXd::Zero(j.cols()));
    EXPECT_TRUE(samples::allZero(result.homogeneousRate));
    const Eigen::VectorXd expected = pinv.solve(j, xdot).jointRates;
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-12 * scaleOf(expected)));
  }
}

TEST(NullSpaceProjectionSolver, RejectsANegativeOrNonFiniteLambda) {
  NullSpaceProjectionOptions options;
  options.lambda = -0.1;
  EXPECT_THROW(NullSpaceProjectionSolver{options}, std::invalid_argument);
  NullSpaceProjectionSolver solver;
  EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  options.lambda = kNaN;
  EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  EXPECT_EQ(solver.options().lambda, 0.0);
}

TEST(NullSpaceProjectionSolver, SecondaryVectorOfTheWrongSizeThrows) {
  NullSpaceProjectionSolver solver;
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(2, 4);
  EXPECT_THROW(solver.solve(j, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

TEST(NullSpaceProjectionSolver, NonFiniteSecondaryVectorIsInvalidInput) {
  NullSpaceProjectionSolver solver;
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(2, 4);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(4);
  v[2] = kNaN;
  EXPECT_TRUE(failedWithZeros(solver.solve(j, Eigen::VectorXd::Ones(2), v),
                              SolveStatus::InvalidInput, 4, 2));
}

}  // namespace
}  // namespace redlab
