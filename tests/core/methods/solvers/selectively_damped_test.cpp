// Selectively damped least squares (Buss and Kim 2005): max |q-dot_j| <= gamma_max always,
// J^+ x-dot when nothing is clamped, and finite rates through a singularity.

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Core>

#include "beyond_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/selectively_damped.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::matricesNear;

TEST(SelectivelyDamped, NeverExceedsGammaMaxOnRandomArms) {
  for (int n : beyond::jointCounts()) {
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      // Any posture, singular ones included.
      const beyond::RandomCase c = beyond::randomCase(n, seed, 0.0);
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed + 7u * static_cast<std::uint32_t>(n));
      SelectivelyDampedOptions options;
      options.gammaMax = samples::uniform(rng, 0.05, 2.0);
      const Eigen::VectorXd xdot = samples::randomVector(rng, 2, -5.0, 5.0);
      SelectivelyDampedResult result;
      SelectivelyDampedSolver(options).solve(c.jacobian, xdot, result);
      ASSERT_TRUE(result.ok());
      EXPECT_LE(result.jointRates.cwiseAbs().maxCoeff(), options.gammaMax * (1.0 + 1e-12));
      for (int i = 0; i < result.rank; ++i)
        EXPECT_LE(result.directionBounds[i], options.gammaMax);
    }
  }
}

TEST(SelectivelyDamped, IsThePseudoInverseWhenNothingIsClamped) {
  for (int n : beyond::jointCounts()) {
    const beyond::RandomCase c = beyond::randomCase(n, 4);
    SCOPED_TRACE("n = " + std::to_string(n));
    const Eigen::VectorXd xdot = Eigen::Vector2d(1e-4, -2e-4);
    SelectivelyDampedResult result;
    SelectivelyDampedSolver{}.solve(c.jacobian, xdot, result);
    ASSERT_FALSE(result.clampedTotal);
    EXPECT_TRUE(
        matricesNear(result.jointRates, beyond::referencePseudoInverse(c.jacobian) * xdot, 1e-12));
    EXPECT_TRUE(matricesNear(c.jacobian * result.jointRates, xdot, 1e-12));
  }
}

TEST(SelectivelyDamped, HandCheckedPrrDirectionBounds) {
  // PRR at Example 2.2 (a): M_i = (1/sigma_i) sum_j |v_ji| |column j| and gamma_i =
  // gamma_max min(1, 1/M_i), from an independent SVD.
  const Eigen::VectorXd q = samples::posture(0.25, kPi / 12, kPi / 3);
  const Eigen::MatrixXd j = endEffectorJacobian(prrArm(), q, TaskSpace::Position);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd rho = j.colwise().norm().transpose();
  SelectivelyDampedResult result;
  SelectivelyDampedSolver{}.solve(j, Eigen::Vector2d(0.5, 0.0), result);
  for (int i = 0; i < 2; ++i) {
    const double ratio = svd.matrixV().col(i).cwiseAbs().dot(rho) / svd.singularValues()[i];
    EXPECT_NEAR(result.jointMotionRatios[i], ratio, 1e-12);
    EXPECT_NEAR(result.directionBounds[i], kDefaultGammaMax * std::min(1.0, 1.0 / ratio), 1e-12);
  }
}

TEST(SelectivelyDamped, StaysBoundedThroughASingularity) {
  // PRR stretched (q3 = 0) is singular for position: the pseudo-inverse would drop the
  // direction, near it blow up; sdls holds every rate within gamma_max.
  for (double q3 : {1e-2, 1e-4, 1e-8, 0.0}) {
    const Eigen::VectorXd q = samples::posture(0.25, 0.4, q3);
    const Eigen::MatrixXd j = endEffectorJacobian(prrArm(), q, TaskSpace::Position);
    SelectivelyDampedResult result;
    SelectivelyDampedSolver{}.solve(j, Eigen::Vector2d(0.0, 0.5), result);
    ASSERT_TRUE(result.ok());
    EXPECT_LE(result.jointRates.cwiseAbs().maxCoeff(), kDefaultGammaMax * (1.0 + 1e-12));
  }
}

TEST(SelectivelyDamped, RefusesANonPositiveGammaMax) {
  SelectivelyDampedOptions options;
  options.gammaMax = 0.0;
  EXPECT_THROW(SelectivelyDampedSolver{options}, std::invalid_argument);
}

}  // namespace
}  // namespace redlab
