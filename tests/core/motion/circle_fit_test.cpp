// The largest circle through x_1 that stays in an arm's reach (fitCircleToReach()): checked
// against the annulus at every degree of the circle, and for maximality by a slightly larger
// circle on the same ray, over random arms, postures and centres.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "redlab/kinematics/arm_reach.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"
#include "redlab/motion/trajectory_path.h"
#include "sample_arms.h"

namespace redlab {
namespace {

// The circle's distances from the base at every degree, against the annulus.
bool circleInside(const Eigen::Vector2d& centre, double radius, const ReachAnnulus& reach,
                  double tolerance) {
  for (int degree = 0; degree < 360; ++degree) {
    const double angle = 2.0 * kPi * degree / 360.0;
    const double distance =
        (centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle))).norm();
    if (distance > reach.outer + tolerance || distance < reach.inner - tolerance)
      return false;
  }
  return true;
}

TEST(CircleFit, TheFittedCircleStaysInReachAndIsTheLargestOnItsRay) {
  std::mt19937 rng(20261225);
  int shrunk = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const ArmModel arm = samples::randomRevoluteArm(1000 + trial, 2 + trial % 4);
    const ReachAnnulus reach = reachAnnulus(arm);
    const Eigen::Vector2d start =
        forwardKinematics(arm, samples::randomPosture(arm, rng), TaskSpace::Position).head<2>();
    const Eigen::Vector2d wanted =
        samples::randomVector(rng, 2, -1.5 * reach.outer, 1.5 * reach.outer);
    const CircleFit fit = fitCircleToReach(start, wanted, reach.inner, reach.outer);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ", x_1 = " << start.transpose()
                                      << ", c = " << wanted.transpose());
    // Through x_1, centre on the ray toward the centre asked for, no larger than asked.
    EXPECT_NEAR((fit.centre - start).norm(), fit.radius, 1e-12);
    EXPECT_NEAR(fit.wantedRadius, (wanted - start).norm(), 1e-12);
    EXPECT_LE(fit.radius, fit.wantedRadius + 1e-15);
    const Eigen::Vector2d along = (wanted - start).normalized();
    EXPECT_NEAR((fit.centre - start - fit.radius * along).norm(), 0.0, 1e-12);
    EXPECT_TRUE(circleInside(fit.centre, fit.radius, reach, 1e-9));
    if (!fit.shrunk) {
      EXPECT_EQ(fit.centre, wanted);
      continue;
    }
    ++shrunk;
    // One percent larger on the same ray leaves the reach somewhere.
    const double larger = std::min(1.01 * fit.radius + 1e-6, fit.wantedRadius);
    EXPECT_FALSE(circleInside(start + larger * along, larger, reach, 1e-6)) << fit.radius;
  }
  EXPECT_GT(shrunk, 40) << "too few circles left the reach to test the bound";
}

TEST(CircleFit, AnUnlimitedSlideNeverShrinksACircle) {
  const ArmModel arm = prrArm();
  const ReachAnnulus reach = reachAnnulus(arm);
  EXPECT_TRUE(std::isinf(reach.outer));
  const Eigen::Vector2d start(1.0, 0.5);
  const CircleFit fit =
      fitCircleToReach(start, Eigen::Vector2d(40.0, -3.0), reach.inner, reach.outer);
  EXPECT_FALSE(fit.shrunk);
}

TEST(CircleFit, TheAnnulusOfARevoluteChainHasItsFoldedHole) {
  ArmModel arm;
  arm.joints = {{JointType::Revolute, 1.0, {}}, {JointType::Revolute, 0.3, {}}};
  const ReachAnnulus reach = reachAnnulus(arm);
  EXPECT_DOUBLE_EQ(reach.outer, 1.3);
  EXPECT_DOUBLE_EQ(reach.inner, 0.7);
  // Every posture's tip lies in it.
  std::mt19937 rng(7);
  for (int k = 0; k < 200; ++k) {
    const double distance =
        forwardKinematics(arm, samples::randomPosture(arm, rng), TaskSpace::Position)
            .head<2>()
            .norm();
    EXPECT_GE(distance, reach.inner - 1e-12);
    EXPECT_LE(distance, reach.outer + 1e-12);
  }
}

}  // namespace
}  // namespace redlab
