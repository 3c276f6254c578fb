// Weighted least norm (Chan and Dubey 1995): pinv without limits, exact on the task with
// them, the weights from the gradient of H, and a failure naming the joint at a limit.

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/LU>

#include "beyond_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::matricesNear;

// Limits around q: each joint's posture lies strictly inside a random range.
ArmModel withLimitsAround(ArmModel arm, const Eigen::VectorXd& q, std::mt19937& rng) {
  for (int i = 0; i < arm.dof(); ++i) {
    JointLimits limits;
    limits.lower = q[i] - samples::uniform(rng, 0.05, 1.0);
    limits.upper = q[i] + samples::uniform(rng, 0.05, 1.0);
    arm.joints[i].limits = limits;
  }
  return arm;
}

double criterion(const ArmModel& arm, const Eigen::VectorXd& q) {
  double h = 0.0;
  for (int i = 0; i < arm.dof(); ++i) {
    const JointLimits& l = *arm.joints[i].limits;
    h += (l.upper - l.lower) * (l.upper - l.lower) / (4.0 * (l.upper - q[i]) * (q[i] - l.lower));
  }
  return h;
}

TEST(WeightedLeastNorm, EqualsPinvWhenNoJointHasLimits) {
  for (int n : beyond::jointCounts()) {
    const beyond::RandomCase c = beyond::randomCase(n, 5, 0.0);
    SCOPED_TRACE("n = " + std::to_string(n));
    std::mt19937 rng(n);
    const Eigen::VectorXd xdot = samples::randomVector(rng, 2, -0.5, 0.5);
    JointLimitWeights weights;
    computeJointLimitWeights(c.arm, c.q, nullptr, weights);
    ASSERT_TRUE(weights.ok());
    EXPECT_TRUE(matricesNear(weights.weights, Eigen::VectorXd::Ones(n), 0.0));
    WeightedLeastNormResult wln;
    WeightedLeastNormSolver{}.solve(c.jacobian, xdot, weights.weights, wln);
    const PseudoInverseResult pinv = PseudoInverseSolver{}.solve(c.jacobian, xdot);
    EXPECT_TRUE(matricesNear(wln.jointRates, pinv.jointRates, 1e-14));
  }
}

TEST(WeightedLeastNorm, MeetsTheTaskWithTheWeightedFormulaAndTheGradientOfH) {
  for (int n : beyond::jointCounts()) {
    const beyond::RandomCase c = beyond::randomCase(n, 9);
    SCOPED_TRACE("n = " + std::to_string(n));
    std::mt19937 rng(n * 3);
    const ArmModel arm = withLimitsAround(c.arm, c.q, rng);
    const Eigen::VectorXd xdot = samples::randomVector(rng, 2, -0.5, 0.5);
    JointLimitWeights weights;
    computeJointLimitWeights(arm, c.q, nullptr, weights);
    ASSERT_TRUE(weights.ok()) << weights.message;
    const Eigen::MatrixXd gradient = samples::centralDifference(
        [&](const Eigen::VectorXd& at) { return Eigen::VectorXd::Constant(1, criterion(arm, at)); },
        c.q, 1e-7);
    EXPECT_TRUE(matricesNear(weights.gradient.transpose(), gradient,
                             1e-5 * std::max(1.0, samples::maxAbs(gradient))));
    EXPECT_TRUE(
        matricesNear(weights.weights, (1.0 + weights.gradient.cwiseAbs().array()).matrix(), 0.0));
    WeightedLeastNormResult result;
    WeightedLeastNormSolver{}.solve(c.jacobian, xdot, weights.weights, result);
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(matricesNear(c.jacobian * result.jointRates, xdot, 1e-9));
    const Eigen::MatrixXd wInv = weights.weights.cwiseInverse().asDiagonal();
    const Eigen::VectorXd expected =
        wInv * c.jacobian.transpose() *
        (c.jacobian * wInv * c.jacobian.transpose()).partialPivLu().solve(xdot);
    EXPECT_TRUE(
        matricesNear(result.jointRates, expected, 1e-8 * samples::maxAbs(expected) + 1e-12));
  }
}

TEST(WeightedLeastNorm, AJointMovingAwayFromItsLimitGetsWeightOne) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{-1.0, 1.0, 0.0};
  const Eigen::VectorXd nearLimit = samples::posture(0.25, 0.8, 0.5);
  const Eigen::VectorXd backFromIt = samples::posture(0.25, 0.7, 0.5);
  JointLimitWeights first;
  computeJointLimitWeights(arm, nearLimit, nullptr, first);
  EXPECT_GT(first.weights[1], 1.0);
  EXPECT_EQ(first.weights[0], 1.0);  // no limits
  const Eigen::VectorXd previous = first.gradient.cwiseAbs();
  JointLimitWeights second;
  computeJointLimitWeights(arm, backFromIt, &previous, second);
  EXPECT_EQ(second.weights[1], 1.0);
  JointLimitWeights towards;
  const Eigen::VectorXd closer = samples::posture(0.25, 0.9, 0.5);
  computeJointLimitWeights(arm, closer, &previous, towards);
  EXPECT_GT(towards.weights[1], first.weights[1]);
}

TEST(WeightedLeastNorm, FailsNamingTheJointAtALimitAndTheResolverReportsIt) {
  ArmModel arm = prrArm();
  arm.joints[2].limits = JointLimits{-1.0, 1.0, 0.0};
  const Eigen::VectorXd q = samples::posture(0.25, 0.3, 1.0);  // q3 at its upper limit
  JointLimitWeights weights;
  computeJointLimitWeights(arm, q, nullptr, weights);
  EXPECT_EQ(weights.failedJoint, 2);
  EXPECT_NE(weights.message.find("joint 3"), std::string::npos) << weights.message;

  ResolverSettings settings;
  settings.method = Method::WeightedLeastNorm;
  VelocityResolver resolver(settings);
  resolver.beginStep(arm, q, 0.0);
  const Resolution r =
      resolver.resolve(endEffectorJacobian(arm, q, TaskSpace::Position), Eigen::Vector2d(0.1, 0.0));
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("joint 3"), std::string::npos) << r.message;
  EXPECT_TRUE(samples::allZero(r.jointRates));
}

// A step solved elsewhere (a live frame) solved again from its Resolution's W and dH/dq: the
// same rates, and the step after compares with that gradient as the original resolver does.
TEST(WeightedLeastNorm, GivenWeightsSolveTheStepAgainAndCarryItsGradient) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{-0.5, 1.0, 0.0};
  // q2 turns away from its upper limit: |dH/dq2| falls, so the second step weights it 1.
  const Eigen::VectorXd first = samples::posture(0.25, 0.9, 0.5);
  const Eigen::VectorXd second = samples::posture(0.25, 0.8, 0.5);
  const Eigen::VectorXd third = samples::posture(0.25, 0.85, 0.5);
  const Eigen::Vector2d xdot(0.1, -0.05);
  ResolverSettings settings;
  settings.method = Method::WeightedLeastNorm;
  VelocityResolver original(settings);
  original.beginStep(arm, first, 0.0);
  original.beginStep(arm, second, 0.0);
  const Eigen::MatrixXd j = endEffectorJacobian(arm, second, TaskSpace::Position);
  const Resolution solved = original.resolve(j, xdot);
  ASSERT_TRUE(solved.ok()) << solved.message;
  ASSERT_EQ(solved.jointWeights[1], 1.0);

  VelocityResolver again(settings);
  again.beginStepWithWeights(solved.jointWeights, solved.limitGradient);
  const Resolution repeated = again.resolve(j, xdot);
  ASSERT_TRUE(repeated.ok()) << repeated.message;
  EXPECT_EQ(repeated.jointWeights, solved.jointWeights);
  EXPECT_EQ(repeated.limitGradient, solved.limitGradient);
  EXPECT_EQ(repeated.jointRates, solved.jointRates);
  // Made afresh at the same posture, W would weight q2 by 1 + |dH/dq2|.
  JointLimitWeights fresh;
  computeJointLimitWeights(arm, second, nullptr, fresh);
  EXPECT_GT(fresh.weights[1], 1.0);

  // q2 back toward the limit: both compare with the second step's gradient.
  original.beginStep(arm, third, 0.0);
  again.beginStep(arm, third, 0.0);
  const Eigen::MatrixXd j3 = endEffectorJacobian(arm, third, TaskSpace::Position);
  const Resolution next = original.resolve(j3, xdot);
  EXPECT_GT(next.jointWeights[1], 1.0);
  EXPECT_EQ(again.resolve(j3, xdot).jointWeights, next.jointWeights);

  EXPECT_THROW(again.beginStepWithWeights(Eigen::Vector3d::Ones(), Eigen::Vector2d::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace redlab
