// Manipulability w = sqrt(det(J J^T)) (manipulability.h) on seeded random arms, at the
// book's postures, and from singular values.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/LU>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/kinematics/manipulability.h"
#include "sample_arms.h"

namespace redlab {
namespace {

TEST(Manipulability, IsTheRootOfDetJJt) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const int n = 2 + static_cast<int>(seed % 6);
    const ArmModel arm = samples::randomArm(seed, n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seed + 1000);
    for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " n " << n);
      const Eigen::MatrixXd j = endEffectorJacobian(arm, q, space);
      if (j.rows() > j.cols())
        continue;
      const double expected = std::sqrt(std::max(0.0, (j * j.transpose()).determinant()));
      EXPECT_NEAR(manipulability(j), expected, 1e-9 * std::max(1.0, expected));
    }
  }
}

TEST(Manipulability, VanishesAtTheSingularPostureOfExample22b) {
  const ArmModel arm = prrArm();
  EXPECT_LT(manipulability(endEffectorJacobian(arm, Eigen::Vector3d(0.25, kPi / 2, 0))), 1e-12);
  const Eigen::MatrixXd regular =
      endEffectorJacobian(arm, Eigen::Vector3d(0.25, kPi / 12, kPi / 3));
  EXPECT_NEAR(manipulability(regular), 1.3226 * 0.5007, 1e-4);
}

TEST(Manipulability, AgreesWithTheSingularValuesOfAnAnalysis) {
  const Eigen::MatrixXd j = endEffectorJacobian(prrArm(), Eigen::Vector3d(0.25, kPi / 12, kPi / 3));
  const JacobianAnalysis analysis = analyzeJacobian(j);
  EXPECT_NEAR(manipulabilityFromSingularValues(analysis.singularValues), manipulability(j), 1e-14);
  EXPECT_NEAR(analysis.manipulability, manipulability(j), 1e-14);
  EXPECT_EQ(manipulability(Eigen::MatrixXd()), 0.0);
  EXPECT_EQ(manipulabilityFromSingularValues(Eigen::VectorXd()), 0.0);
}

}  // namespace
}  // namespace redlab
