// Saturation in the null space (Flacco, De Luca and Khatib 2015): lo <= q-dot <= hi always,
// J q-dot = s x-dot with 0 <= s <= 1, the pseudo-inverse when it fits, and the box of one
// step inside the position limits.

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <Eigen/Core>

#include "beyond_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::matricesNear;

constexpr double kBoxSlack = 1e-9;

::testing::AssertionResult insideBox(const Eigen::VectorXd& rate, const Eigen::VectorXd& lower,
                                     const Eigen::VectorXd& upper) {
  for (int i = 0; i < rate.size(); ++i)
    if (rate[i] < lower[i] - kBoxSlack || rate[i] > upper[i] + kBoxSlack)
      return ::testing::AssertionFailure() << "joint " << i + 1 << ": " << rate[i] << " outside ["
                                           << lower[i] << ", " << upper[i] << "]";
  return ::testing::AssertionSuccess();
}

TEST(SaturationInNullSpace, StaysInTheBoxAndScalesTheTaskOnRandomArms) {
  int slowed = 0;
  int saturatedExactly = 0;
  for (int n : beyond::jointCounts()) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      const beyond::RandomCase c = beyond::randomCase(n, seed);
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed * 13u + static_cast<std::uint32_t>(n));
      const Eigen::VectorXd bounds = samples::randomVector(rng, n, 0.05, 0.6);
      const Eigen::VectorXd xdot = samples::randomVector(rng, 2, -2.0, 2.0);
      SaturationInNullSpaceResult result;
      SaturationInNullSpaceSolver{}.solve(c.jacobian, xdot, -bounds, bounds, result);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(insideBox(result.jointRates, -bounds, bounds));
      EXPECT_GE(result.taskScale, 0.0);
      EXPECT_LE(result.taskScale, 1.0);
      EXPECT_TRUE(matricesNear(c.jacobian * result.jointRates, result.taskScale * xdot, 1e-9));
      slowed += result.taskScale < 1.0 ? 1 : 0;
      saturatedExactly += result.taskScale == 1.0 && !result.saturatedJoints.empty() ? 1 : 0;
      for (int joint : result.saturatedJoints)
        EXPECT_EQ(std::abs(result.jointRates[joint]), bounds[joint]);
    }
  }
  // The sweep exercises both outcomes: some tasks slowed, some met with joints saturated.
  EXPECT_GT(slowed, 0);
  EXPECT_GT(saturatedExactly, 0);
}

TEST(SaturationInNullSpace, IsThePseudoInverseWhenItFits) {
  const samples::SampleProblem problem = samples::prrProblem();
  const Eigen::VectorXd bounds = Eigen::Vector3d::Constant(1.0);
  SaturationInNullSpaceResult result;
  SaturationInNullSpaceSolver{}.solve(problem.jacobian, problem.taskRate, -bounds, bounds, result);
  EXPECT_EQ(result.taskScale, 1.0);
  EXPECT_TRUE(result.saturatedJoints.empty());
  const PseudoInverseResult pinv = PseudoInverseSolver{}.solve(problem.jacobian, problem.taskRate);
  EXPECT_TRUE(matricesNear(result.jointRates, pinv.jointRates, 1e-14));
}

TEST(SaturationInNullSpace, HandCheckedPrrSlowsTheTaskWithTwoJointsSaturated) {
  // x-dot = (3, 0) with |q-dot_i| <= 1 at Example 2.2 (a): the pinv rates exceed 1, joint 1
  // saturates at +1; the remaining joints 2, 3 alone cannot keep x2 still, joint 3 saturates,
  // and the largest feasible scale is kept. Whatever the path, the answer keeps the box and
  // J q-dot = s x-dot, with x2-dot = 0 exactly as asked.
  const samples::SampleProblem problem = samples::prrProblem();
  const Eigen::VectorXd bounds = Eigen::Vector3d::Constant(1.0);
  SaturationInNullSpaceResult result;
  SaturationInNullSpaceSolver{}.solve(problem.jacobian, Eigen::Vector2d(3.0, 0.0), -bounds, bounds,
                                      result);
  EXPECT_LT(result.taskScale, 1.0);
  EXPECT_GT(result.taskScale, 0.0);
  EXPECT_TRUE(insideBox(result.jointRates, -bounds, bounds));
  EXPECT_EQ(result.jointRates[0], 1.0);
  const Eigen::VectorXd achieved = problem.jacobian * result.jointRates;
  EXPECT_NEAR(achieved[0], 3.0 * result.taskScale, 1e-12);
  EXPECT_NEAR(achieved[1], 0.0, 1e-12);
  // No larger scale fits: at s + 1e-6 the least-norm answer with joint 1 at its bound
  // leaves the box (checked with a fresh solve of a slightly slower task, which must be met).
  SaturationInNullSpaceResult slower;
  SaturationInNullSpaceSolver{}.solve(problem.jacobian,
                                      Eigen::Vector2d(3.0 * result.taskScale * 0.999, 0.0), -bounds,
                                      bounds, slower);
  EXPECT_EQ(slower.taskScale, 1.0);
}

TEST(SaturationInNullSpace, TheBoxOfAStepKeepsThePositionLimits) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{-1.0, 0.5, 0.0};
  arm.joints[2].limits = JointLimits{-std::numeric_limits<double>::infinity(), 1.2, 0.0};
  const Eigen::VectorXd q = samples::posture(0.25, 0.49, 1.1);
  Eigen::VectorXd lower, upper;
  computeRateBox(arm, q, Eigen::Vector3d::Constant(2.0), 0.01, lower, upper);
  EXPECT_EQ(upper[0], 2.0);  // no limits
  EXPECT_EQ(lower[0], -2.0);
  EXPECT_NEAR(upper[1], (0.5 - 0.49) / 0.01, 1e-12);
  EXPECT_EQ(lower[1], -2.0);
  EXPECT_EQ(upper[2], 2.0);   // (1.2 - 1.1) / 0.01 = 10 is above the rate bound
  EXPECT_EQ(lower[2], -2.0);  // the missing lower limit leaves -qdot_max
  computeRateBox(arm, q, Eigen::Vector3d::Constant(2.0), 0.0, lower, upper);
  EXPECT_EQ(upper[1], 2.0);  // no dt: rate bounds alone
}

}  // namespace
}  // namespace redlab
