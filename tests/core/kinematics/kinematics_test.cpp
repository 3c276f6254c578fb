// Forward and differential kinematics: the book's closed forms for the presets, and properties
// that hold for every arm (frame points, analytic Jacobians against finite differences).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::centralDifference;
using samples::matricesNear;
using samples::maxAbs;

constexpr double kStep = 1e-6;
constexpr double kRelativeTolerance = 1e-7;

/// Joint counts of the random-arm properties: every n from 3 to 30, and one long arm.
std::vector<int> jointCounts() {
  std::vector<int> counts;
  for (int n = 3; n <= 30; ++n)
    counts.push_back(n);
  counts.push_back(100);
  return counts;
}

std::uint32_t seedFor(int n) {
  return 1000u + static_cast<std::uint32_t>(n);
}

/// Tolerance for comparing an analytic Jacobian with central differences.
double differenceTolerance(const Eigen::MatrixXd& jacobian) {
  return kRelativeTolerance * std::max(1.0, maxAbs(jacobian));
}

Eigen::Vector2d direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

using samples::posture;

/// The postures the chapter uses for the PRR arm, and a few more.
std::vector<Eigen::VectorXd> prrPostures() {
  return {posture(0.25, kPi / 12, kPi / 3), posture(0.25, kPi / 2, 0.0), posture(0.0, 0.5, 0.5),
          posture(0.0, 0.0, 0.0), posture(-0.7, -2.1, 2.9)};
}

// --- Presets -------------------------------------------------------------------------------

TEST(PrrPreset, ForwardKinematicsIsEq2_8And2_9) {
  for (const ArmModel& arm : {prrArm(), prrArm(0.3, 0.8)}) {
    const double l2 = arm.joints[1].length;
    const double l3 = arm.joints[2].length;
    for (const Eigen::VectorXd& q : prrPostures()) {
      const Eigen::VectorXd x = forwardKinematics(arm, q);
      ASSERT_EQ(x.size(), 2);
      EXPECT_NEAR(x[0], q[0] + l2 * std::cos(q[1]) + l3 * std::cos(q[1] + q[2]), 1e-14);
      EXPECT_NEAR(x[1], l2 * std::sin(q[1]) + l3 * std::sin(q[1] + q[2]), 1e-14);
    }
  }
}

TEST(PrrPreset, OrientationIsTheSumOfTheRevoluteAngles) {
  const ArmModel arm = prrArm();
  for (const Eigen::VectorXd& q : prrPostures()) {
    const Eigen::VectorXd pose = forwardKinematics(arm, q, TaskSpace::PositionOrientation);
    ASSERT_EQ(pose.size(), 3);
    EXPECT_NEAR(pose[2], q[1] + q[2], 1e-15);
    EXPECT_NEAR(endEffectorOrientation(arm, q), q[1] + q[2], 1e-15);
    EXPECT_TRUE(matricesNear(pose.head(2), forwardKinematics(arm, q), 0.0));
  }
}

TEST(PrrPreset, JacobianIsEq2_14) {
  const ArmModel arm = prrArm();
  const double l2 = 0.5;
  const double l3 = 0.5;
  for (const Eigen::VectorXd& q : prrPostures()) {
    const double s2 = std::sin(q[1]);
    const double c2 = std::cos(q[1]);
    const double s23 = std::sin(q[1] + q[2]);
    const double c23 = std::cos(q[1] + q[2]);
    Eigen::MatrixXd expected(2, 3);
    expected << 1.0, -l2 * s2 - l3 * s23, -l3 * s23,  //
        0.0, l2 * c2 + l3 * c23, l3 * c23;
    EXPECT_TRUE(matricesNear(endEffectorJacobian(arm, q), expected, 1e-14));
  }
}

TEST(RrpPreset, ForwardKinematicsIsTheProjectReadingOfProblem2_1) {
  for (const ArmModel& arm : {rrpArm(), rrpArm(0.7, 0.4, 0.2)}) {
    const double l1 = arm.joints[0].length;
    const double l2 = arm.joints[1].length;
    const double l3 = arm.joints[2].length;
    for (const Eigen::VectorXd& q : {posture(kPi / 12, kPi / 3, 0.25), posture(kPi / 2, 0.0, 0.25),
                                     posture(-1.0, 2.5, -0.1), posture(kPi / 6, kPi / 12, 0.0)}) {
      const Eigen::Vector2d expected =
          l1 * direction(q[0]) + (l2 + l3 + q[2]) * direction(q[0] + q[1]);
      EXPECT_TRUE(matricesNear(forwardKinematics(arm, q), expected, 1e-14));
    }
  }
}

TEST(Presets, LookUpByNameIgnoresCase) {
  ASSERT_TRUE(presetArm("prr").has_value());
  ASSERT_TRUE(presetArm("RrP").has_value());
  EXPECT_EQ(presetArm("prr")->name, "PRR");
  EXPECT_EQ(presetArm("RrP")->name, "RRP");
  EXPECT_FALSE(presetArm("RRR").has_value());
  for (const std::string& name : presetArmNames())
    EXPECT_TRUE(presetArm(name).has_value());
}

// --- Degree of redundancy and model checks --------------------------------------------------

TEST(DegreeOfRedundancy, PrrArmIsRedundantByOneForThePositionTask) {
  // Example 2.1 (a): n = 3, m = 2, r = 1.
  EXPECT_EQ(degreeOfRedundancy(prrArm(), TaskSpace::Position), 1);
  EXPECT_EQ(degreeOfRedundancy(prrArm(), TaskSpace::PositionOrientation), 0);
}

TEST(DegreeOfRedundancy, IsJointCountMinusTaskDimension) {
  for (int n = 1; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    EXPECT_EQ(degreeOfRedundancy(arm, TaskSpace::Position), n - 2);
    EXPECT_EQ(degreeOfRedundancy(arm, TaskSpace::PositionOrientation), n - 3);
  }
}

TEST(ValidateArmModel, AcceptsPresetsAndRandomArms) {
  EXPECT_EQ(validateArmModel(prrArm()), "");
  EXPECT_EQ(validateArmModel(rrpArm()), "");
  for (int n = 3; n <= 30; ++n)
    EXPECT_EQ(validateArmModel(samples::randomArm(seedFor(n), n)), "");
}

TEST(ValidateArmModel, AcceptsEqualLimits) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{0.3, 0.3};
  EXPECT_EQ(validateArmModel(arm), "");
}

TEST(ValidateArmModel, ReportsANegativeLengthWithTheJoint) {
  ArmModel arm = prrArm();
  arm.joints[2].length = -0.1;
  const std::string message = validateArmModel(arm);
  EXPECT_NE(message.find("joint 3"), std::string::npos) << message;
  EXPECT_NE(message.find("negative"), std::string::npos) << message;
}

TEST(ValidateArmModel, ReportsLowerLimitAboveUpperLimit) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{0.2, -0.2};
  const std::string message = validateArmModel(arm);
  EXPECT_NE(message.find("joint 2"), std::string::npos) << message;
  EXPECT_NE(message.find("lower limit"), std::string::npos) << message;
}

TEST(ValidateArmModel, ReportsNonFiniteNumbersAndAnEmptyArm) {
  ArmModel arm = prrArm();
  arm.joints[0].length = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validateArmModel(arm), "");
  arm = prrArm();
  arm.joints[0].limits = JointLimits{std::numeric_limits<double>::quiet_NaN(), 1.0};
  EXPECT_NE(validateArmModel(arm), "");
  EXPECT_NE(validateArmModel(ArmModel{}), "");
}

TEST(CheckPosture, AcceptsAFiniteVectorOfTheRightSize) {
  EXPECT_NO_THROW(checkPosture(prrArm(), posture(0.25, 0.1, -0.2)));
}

TEST(CheckPosture, ThrowsForTheWrongSize) {
  const ArmModel arm = prrArm();
  EXPECT_THROW(checkPosture(arm, Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(checkPosture(arm, Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW(checkPosture(arm, Eigen::VectorXd()), std::invalid_argument);
}

TEST(CheckPosture, ThrowsForNaNOrInfinity) {
  const ArmModel arm = prrArm();
  EXPECT_THROW(checkPosture(arm, posture(0.0, std::nan(""), 0.0)), std::invalid_argument);
  EXPECT_THROW(checkPosture(arm, posture(std::numeric_limits<double>::infinity(), 0.0, 0.0)),
               std::invalid_argument);
}

TEST(CheckPosture, FindsANonFiniteEntryAnywhereAndAcceptsEveryFiniteOne) {
  // The test reads exponent bits, so the edge cases of the encoding are worth a look: every
  // position in arms of 1 to 9 joints, NaN of either sign and both infinities against the
  // largest, smallest, subnormal and signed-zero finite values.
  using limits = std::numeric_limits<double>;
  const double notFinite[] = {limits::quiet_NaN(), -limits::quiet_NaN(), limits::infinity(),
                              -limits::infinity()};
  const double finite[] = {limits::max(),
                           limits::lowest(),
                           limits::min(),
                           limits::denorm_min(),
                           -limits::denorm_min(),
                           -0.0,
                           1.0};
  for (int n = 1; n <= 9; ++n) {
    const ArmModel arm = samples::randomRevoluteArm(static_cast<std::uint32_t>(n), n);
    for (int at = 0; at < n; ++at) {
      for (double value : notFinite) {
        Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.25);
        q[at] = value;
        EXPECT_THROW(checkPosture(arm, q), std::invalid_argument) << n << " joints, at " << at;
      }
      for (double value : finite) {
        Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.25);
        q[at] = value;
        EXPECT_NO_THROW(checkPosture(arm, q)) << n << " joints, " << value << " at " << at;
      }
    }
  }
}

TEST(CheckPosture, GuardsEveryKinematicsFunction) {
  const ArmModel arm = prrArm();
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(2);
  const Eigen::VectorXd notFinite = posture(0.0, std::nan(""), 0.0);
  for (const Eigen::VectorXd& q : {wrong, notFinite}) {
    EXPECT_THROW(forwardKinematics(arm, q), std::invalid_argument);
    EXPECT_THROW(endEffectorJacobian(arm, q), std::invalid_argument);
    EXPECT_THROW(framePoints(arm, q), std::invalid_argument);
    EXPECT_THROW(framePointJacobian(arm, q, 1), std::invalid_argument);
    EXPECT_THROW(linkPointJacobian(arm, q, 1, 0.2), std::invalid_argument);
    EXPECT_THROW(linkAngle(arm, q, 1), std::invalid_argument);
  }
}

// --- Frame points ---------------------------------------------------------------------------

TEST(FramePoints, FirstIsTheBaseAndLastIsTheEndEffector) {
  for (int n : jointCounts()) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    const Eigen::Matrix2Xd points = framePoints(arm, q);
    ASSERT_EQ(points.cols(), n + 1);
    EXPECT_EQ(points(0, 0), 0.0);
    EXPECT_EQ(points(1, 0), 0.0);
    EXPECT_TRUE(matricesNear(points.col(n), forwardKinematics(arm, q), 1e-12));
  }
}

TEST(FramePoints, ConsecutivePointsAreOneLinkApartAlongTheLinkDirection) {
  for (int n : jointCounts()) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n) + 1);
    const Eigen::Matrix2Xd points = framePoints(arm, q);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d link = linkLength(arm, q, i) * direction(linkAngle(arm, q, i));
      EXPECT_TRUE(matricesNear(points.col(i + 1) - points.col(i), link, 1e-12)) << "link " << i;
    }
  }
}

TEST(FramePoints, OutputFormResizesItsArgument) {
  const ArmModel arm = samples::randomArm(7, 9);
  const Eigen::VectorXd q = samples::randomPosture(arm, 7);
  Eigen::Matrix2Xd points(2, 3);
  framePoints(arm, q, points);
  EXPECT_TRUE(matricesNear(points, framePoints(arm, q), 0.0));
}

// --- End-effector Jacobian ------------------------------------------------------------------

void expectJacobianMatchesDifferences(TaskSpace space) {
  for (int n : jointCounts()) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n) + 2);
    const Eigen::MatrixXd analytic = endEffectorJacobian(arm, q, space);
    ASSERT_EQ(analytic.rows(), taskDimension(space));
    ASSERT_EQ(analytic.cols(), n);
    const Eigen::MatrixXd numeric = centralDifference(
        [&](const Eigen::VectorXd& x) { return forwardKinematics(arm, x, space); }, q, kStep);
    EXPECT_TRUE(matricesNear(analytic, numeric, differenceTolerance(analytic)));
  }
}

TEST(EndEffectorJacobian, PositionMatchesCentralDifferences) {
  expectJacobianMatchesDifferences(TaskSpace::Position);
}

TEST(EndEffectorJacobian, PositionOrientationMatchesCentralDifferences) {
  expectJacobianMatchesDifferences(TaskSpace::PositionOrientation);
}

TEST(EndEffectorJacobian, OrientationRowCountsRevoluteJointsOnly) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    const Eigen::MatrixXd jacobian = endEffectorJacobian(arm, q, TaskSpace::PositionOrientation);
    for (int j = 0; j < n; ++j)
      EXPECT_EQ(jacobian(2, j), arm.joints[j].type == JointType::Revolute ? 1.0 : 0.0);
  }
}

TEST(EndEffectorJacobian, PositionRowsAreTheSameInBothTaskSpaces) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    EXPECT_TRUE(matricesNear(endEffectorJacobian(arm, q, TaskSpace::PositionOrientation).topRows(2),
                             endEffectorJacobian(arm, q, TaskSpace::Position), 0.0));
  }
}

TEST(EndEffectorJacobian, OutputFormOverwritesAMatrixOfAnotherSize) {
  const ArmModel arm = samples::randomArm(11, 12);
  const Eigen::VectorXd q = samples::randomPosture(arm, 11);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Constant(5, 4, 42.0);
  endEffectorJacobian(arm, q, TaskSpace::PositionOrientation, jacobian);
  EXPECT_TRUE(
      matricesNear(jacobian, endEffectorJacobian(arm, q, TaskSpace::PositionOrientation), 0.0));
  // A second call into the now correctly sized matrix gives the same again.
  endEffectorJacobian(arm, q, TaskSpace::PositionOrientation, jacobian);
  EXPECT_TRUE(
      matricesNear(jacobian, endEffectorJacobian(arm, q, TaskSpace::PositionOrientation), 0.0));
}

// --- Frame-point and link-point Jacobians ---------------------------------------------------

TEST(FramePointJacobian, MatchesCentralDifferencesOfEveryFramePoint) {
  for (int n : jointCounts()) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n) + 3);
    for (int k = 0; k <= n; ++k) {
      const Eigen::MatrixXd analytic = framePointJacobian(arm, q, k);
      ASSERT_EQ(analytic.rows(), 2);
      ASSERT_EQ(analytic.cols(), n);
      const Eigen::MatrixXd numeric = centralDifference(
          [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return framePoints(arm, x).col(k); },
          q, kStep);
      EXPECT_TRUE(matricesNear(analytic, numeric, differenceTolerance(analytic))) << "k = " << k;
    }
  }
}

TEST(FramePointJacobian, BaseDoesNotMoveAndLastPointIsTheEndEffector) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    EXPECT_TRUE(samples::allZero(framePointJacobian(arm, q, 0)));
    EXPECT_TRUE(matricesNear(framePointJacobian(arm, q, n), endEffectorJacobian(arm, q), 1e-12));
  }
}

TEST(FramePointJacobian, PointIsMovedOnlyByTheJointsBeforeIt) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    for (int k = 0; k < n; ++k)
      EXPECT_TRUE(samples::allZero(framePointJacobian(arm, q, k).rightCols(n - k))) << k;
  }
}

TEST(FramePointJacobian, ThrowsForAnIndexOutsideTheChain) {
  const ArmModel arm = prrArm();
  const Eigen::VectorXd q = posture(0.1, 0.2, 0.3);
  EXPECT_THROW(framePointJacobian(arm, q, -1), std::invalid_argument);
  EXPECT_THROW(framePointJacobian(arm, q, 4), std::invalid_argument);
}

/// The material point at distance s from the start of `link`, carried by the link.
Eigen::Vector2d materialPoint(const ArmModel& arm, const Eigen::VectorXd& q, int link, double s) {
  return framePoints(arm, q).col(link) + s * direction(linkAngle(arm, q, link));
}

TEST(LinkPointJacobian, MatchesCentralDifferencesOfTheMaterialPoint) {
  for (int n : jointCounts()) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n) + 4);
    // n = 100 is checked on a sample of links to keep the run short.
    const int stride = n > 30 ? 7 : 1;
    for (int link = 0; link < n; link += stride) {
      const double length = linkLength(arm, q, link);
      for (double s : {0.0, 0.37 * length, length, 1.5 * length, -0.2}) {
        const Eigen::MatrixXd analytic = linkPointJacobian(arm, q, link, s);
        const Eigen::MatrixXd numeric = centralDifference(
            [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
              return materialPoint(arm, x, link, s);
            },
            q, kStep);
        EXPECT_TRUE(matricesNear(analytic, numeric, differenceTolerance(analytic)))
            << "link " << link << ", s = " << s;
      }
    }
  }
}

TEST(LinkPointJacobian, OwnColumnOfAPrismaticLinkIsZero) {
  int prismaticLinksSeen = 0;
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    for (int link = 0; link < n; ++link) {
      if (arm.joints[link].type != JointType::Prismatic)
        continue;
      ++prismaticLinksSeen;
      const Eigen::MatrixXd jacobian =
          linkPointJacobian(arm, q, link, 0.6 * arm.joints[link].length);
      EXPECT_TRUE(samples::allZero(jacobian.col(link))) << "n = " << n << ", link " << link;
    }
  }
  EXPECT_GT(prismaticLinksSeen, 20);
}

TEST(LinkPointJacobian, LaterJointsDoNotMoveThePoint) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    for (int link = 0; link < n; ++link)
      EXPECT_TRUE(samples::allZero(linkPointJacobian(arm, q, link, 0.3).rightCols(n - link - 1)));
  }
}

TEST(LinkPointJacobian, AtTheLinkEndItIsTheNextFramePointJacobianExceptForASlide) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    for (int link = 0; link < n; ++link) {
      Eigen::MatrixXd expected = framePointJacobian(arm, q, link + 1);
      // Sliding joint `link` moves the frame point x_{link+2} but not the material point.
      if (arm.joints[link].type == JointType::Prismatic)
        expected.col(link).setZero();
      EXPECT_TRUE(
          matricesNear(linkPointJacobian(arm, q, link, linkLength(arm, q, link)), expected, 1e-12))
          << "n = " << n << ", link " << link;
    }
  }
}

TEST(LinkPointJacobian, OutputFormMatchesTheAllocatingForm) {
  const ArmModel arm = samples::randomArm(5, 8);
  const Eigen::VectorXd q = samples::randomPosture(arm, 5);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Constant(2, 8, 3.0);
  linkPointJacobian(arm, q, 4, 0.25, jacobian);
  EXPECT_TRUE(matricesNear(jacobian, linkPointJacobian(arm, q, 4, 0.25), 0.0));
}

TEST(LinkPointJacobian, ThrowsForABadLinkOrDistance) {
  const ArmModel arm = prrArm();
  const Eigen::VectorXd q = posture(0.1, 0.2, 0.3);
  EXPECT_THROW(linkPointJacobian(arm, q, -1, 0.1), std::invalid_argument);
  EXPECT_THROW(linkPointJacobian(arm, q, 3, 0.1), std::invalid_argument);
  EXPECT_THROW(linkPointJacobian(arm, q, 1, std::nan("")), std::invalid_argument);
}

TEST(Example2_9, CriticalPointJacobianOfLinkTwoIsEq2_117) {
  const ArmModel arm = prrArm();
  const Eigen::Vector2d obstacle(0.6, 0.0);
  for (const Eigen::VectorXd& q :
       {posture(0.0, 0.5, 0.5), posture(0.1841, 0.3668, -0.4254), posture(0.3, -0.4, 1.0)}) {
    // Eq. 2.111-2.113: x_2 = [q1, 0], e_2 = [cos q2, sin q2], alpha_2 = e_2^T (x_o - x_2).
    const Eigen::Vector2d x2(q[0], 0.0);
    const Eigen::Vector2d e2 = direction(q[1]);
    const double alpha = e2.dot(obstacle - x2);
    Eigen::MatrixXd expected(2, 3);
    expected << 1.0, -alpha * std::sin(q[1]), 0.0,  //
        0.0, alpha * std::cos(q[1]), 0.0;
    EXPECT_TRUE(matricesNear(linkPointJacobian(arm, q, 1, alpha), expected, 1e-14));
  }
}

}  // namespace
}  // namespace redlab
