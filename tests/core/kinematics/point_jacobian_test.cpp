// The Jacobians of a frame point and of any point on a link (Eq. 2.110, 2.117) against central
// differences, and Example 2.9's critical-point Jacobian of link 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinematics_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using namespace kinematics_checks;
using samples::centralDifference;
using samples::matricesNear;
using samples::posture;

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
