// The self-motion manifold: the end-effector stays put along it, the steps are tangent to the
// null space, and the costs along it behave as gradient projection expects.
#include <gtest/gtest.h>

#include <cmath>

#include "redlab/kinematics/self_motion.h"
#include "sample_arms.h"

namespace redlab {
namespace {

TEST(SelfMotion, KeepsTheEndEffectorInPlaceOnRandomArms) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const int n = 3 + static_cast<int>(seed % 5);
    const ArmModel arm = samples::randomArm(seed, n);
    const Eigen::VectorXd q0 = samples::randomPosture(arm, seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", n = " + std::to_string(n));
    const SelfMotionPath path = traceSelfMotion(arm, TaskSpace::Position, q0, 40, 0.02);
    ASSERT_GT(path.size(), 1);
    EXPECT_EQ(path.postures.col(path.origin), q0);
    const Eigen::VectorXd x0 = forwardKinematics(arm, q0, TaskSpace::Position);
    for (int k = 0; k < path.size(); ++k)
      EXPECT_LT((forwardKinematics(arm, path.postures.col(k), TaskSpace::Position) - x0).norm(),
                1e-9);
    for (int k = 1; k < path.size(); ++k)
      EXPECT_GT(path.arcLength[k], path.arcLength[k - 1]) << "ordered by arc length";
  }
}

TEST(SelfMotion, PrrArmSlidesTheBaseWhileTheLinksTurn) {
  const ArmModel arm = prrArm();
  const Eigen::Vector3d q0(0.25, kPi / 12, kPi / 3);  // Example 2.2 (a)
  const SelfMotionPath path = traceSelfMotion(arm, TaskSpace::Position, q0, 50, 0.02);
  const Eigen::VectorXd first = path.postures.col(0);
  const Eigen::VectorXd last = path.postures.col(path.size() - 1);
  EXPECT_GT(std::abs(last[0] - first[0]), 0.05) << "the prismatic joint moves";
  EXPECT_GT(std::abs(last[2] - first[2]), 0.05) << "so does the elbow";
}

TEST(SelfMotion, SettlesAtTheNearestOptimumInTheImprovingDirection) {
  const std::vector<double> values = {5, 3, 1, 2, 4, 6, 5};
  EXPECT_EQ(settlingIndex(values, 4, /*maximize=*/false), 2);
  EXPECT_EQ(settlingIndex(values, 4, /*maximize=*/true), 5);
  EXPECT_EQ(settlingIndex(values, 2, /*maximize=*/false), 2) << "already at the minimum";
}

TEST(SelfMotion, ManipulabilityIsZeroAtTheSingularPosture) {
  const ArmModel arm = prrArm();
  // Example 2.2 (b): the singular posture has w = 0.
  EXPECT_NEAR(manipulability(arm, TaskSpace::Position, Eigen::Vector3d(0.25, kPi / 2, 0)), 0.0,
              1e-12);
}

}  // namespace
}  // namespace redlab
