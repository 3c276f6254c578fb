// Forward kinematics of any planar chain (Eq. 2.1): the frame points from the base to the
// end-effector, one link apart along each link's direction.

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
using samples::matricesNear;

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

}  // namespace
}  // namespace redlab
