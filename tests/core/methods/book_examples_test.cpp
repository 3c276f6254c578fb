// Examples 2.1-2.5 of the chapter, number by number, to the 4 decimals the book prints.
// Where the book misprints a value, the test asserts the value the book's own data gives and
// names the erratum (docs/errata.md).

#include <gtest/gtest.h>

#include <cmath>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "redlab/methods/tasks/additional_task.h"
#include "sample_arms.h"

namespace redlab {
namespace {

// Half a unit in the fourth decimal: a value printed as 0.4466 lies in [0.44655, 0.44665].
using samples::kPrinted;

void expectMatrixPrinted(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& printed) {
  ASSERT_EQ(actual.rows(), printed.rows());
  ASSERT_EQ(actual.cols(), printed.cols());
  for (int i = 0; i < printed.rows(); ++i)
    for (int j = 0; j < printed.cols(); ++j)
      EXPECT_NEAR(actual(i, j), printed(i, j), kPrinted)
          << "entry (" << i + 1 << "," << j + 1 << ")";
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double value : values)
    v[i++] = value;
  return v;
}

Eigen::MatrixXd mat(int rows, int cols, std::initializer_list<double> rowMajor) {
  Eigen::MatrixXd m(rows, cols);
  auto it = rowMajor.begin();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      m(i, j) = *it++;
  return m;
}

// The two postures the velocity examples use, and their desired end-effector velocity.
const Eigen::VectorXd kRegularPosture = vec({0.25, kPi / 12, kPi / 3});
const Eigen::VectorXd kSingularPosture = vec({0.25, kPi / 2, 0.0});
const Eigen::VectorXd kDesiredVelocity = vec({0.5, 0.0});

TEST(Example2_1, DegreeOfRedundancyIsOne) {
  const ArmModel arm = prrArm();
  EXPECT_EQ(arm.dof(), 3);
  EXPECT_EQ(taskDimension(TaskSpace::Position), 2);
  EXPECT_EQ(degreeOfRedundancy(arm, TaskSpace::Position), 1);
}

TEST(Example2_1, JacobianIsEquation2_14) {
  const double l2 = 0.5, l3 = 0.5;
  const ArmModel arm = prrArm(l2, l3);
  for (const Eigen::VectorXd& q :
       {kRegularPosture, kSingularPosture, vec({-0.3, 1.1, -2.0}), vec({1.7, -2.5, 0.4})}) {
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
    const Eigen::MatrixXd expected =
        mat(2, 3, {1, -l2 * s2 - l3 * s23, -l3 * s23, 0, l2 * c2 + l3 * c23, l3 * c23});
    EXPECT_TRUE(endEffectorJacobian(arm, q).isApprox(expected, 1e-14));
    // Eq. 2.8-2.10.
    const Eigen::VectorXd x = forwardKinematics(arm, q);
    EXPECT_NEAR(x[0], q[0] + l2 * c2 + l3 * c23, 1e-15);
    EXPECT_NEAR(x[1], l2 * s2 + l3 * s23, 1e-15);
  }
}

TEST(Example2_2, RegularPostureJacobianAndPseudoInverse) {
  const Eigen::MatrixXd jacobian = endEffectorJacobian(prrArm(), kRegularPosture);
  expectMatrixPrinted(jacobian, mat(2, 3, {1.0000, -0.6124, -0.4830, 0.0000, 0.6124, 0.1294}));
  EXPECT_EQ(analyzeJacobian(jacobian).rank, 2);

  // Eq. 2.23-2.24 by the full-row-rank formula. Erratum E2: the book prints 0.0634 for entry
  // (2,1); J^T (J J^T)^-1 gives 0.0639, which Eq. 2.25's 0.0319 = 0.5 * 0.0639 confirms.
  PseudoInverseOptions keep;
  keep.keepMatrices = true;
  RowRankOptions rowRankKeep;
  rowRankKeep.keepMatrices = true;
  const RowRankResult rowRank =
      RowRankPseudoInverseSolver(rowRankKeep).solve(jacobian, kDesiredVelocity);
  ASSERT_TRUE(rowRank.ok());
  const Eigen::MatrixXd printedInverse =
      mat(3, 2, {0.8931, 0.9974, 0.0639, 1.6345, -0.3023, -0.0072});
  expectMatrixPrinted(rowRank.pseudoInverse, printedInverse);
  const PseudoInverseResult svd = PseudoInverseSolver(keep).solve(jacobian, kDesiredVelocity);
  expectMatrixPrinted(svd.pseudoInverse, printedInverse);

  // Eq. 2.25.
  const Eigen::VectorXd printedRates = vec({0.4466, 0.0319, -0.1511});
  expectMatrixPrinted(rowRank.jointRates, printedRates);
  expectMatrixPrinted(svd.jointRates, printedRates);
  EXPECT_LT(svd.taskError.norm(), 1e-12);
}

TEST(Example2_2, SingularPostureSvd) {
  const Eigen::MatrixXd jacobian = endEffectorJacobian(prrArm(), kSingularPosture);
  expectMatrixPrinted(jacobian, mat(2, 3, {1.00, -1.00, -0.50, 0.00, 0.00, 0.00}));

  const JacobianAnalysis analysis = analyzeJacobian(jacobian);
  EXPECT_EQ(analysis.rank, 1);  // m' = 1
  // Eq. 2.27: sigma = diag(1.5, 0).
  expectMatrixPrinted(analysis.singularValues, vec({1.5000, 0.0000}));
  // Singular vectors are unique up to sign for sigma_1; u_2 only up to sign as well.
  const Eigen::MatrixXd printedU = mat(2, 2, {-1.0000, 0.0000, 0.0000, 1.0000});
  for (int i = 0; i < 2; ++i) {
    const double sign = analysis.u.col(i).dot(printedU.col(i)) < 0 ? -1.0 : 1.0;
    expectMatrixPrinted(sign * analysis.u.col(i), printedU.col(i));
  }
  // Eq. 2.28: v_1 up to sign; v_2, v_3 span the two-dimensional null space, where any
  // orthonormal basis is valid, so the spans are compared through their projectors.
  // Erratum E1: entry (1,2) is printed -0.7452; the unit vector (-sqrt(5)/3, -4/(3 sqrt(5)),
  // -2/(3 sqrt(5))) orthogonal to v_1 and v_3 has -0.7454 there (the other entries agree).
  const Eigen::MatrixXd printedV =
      mat(3, 3, {-0.6667, -0.7454, -0.0000, 0.6667, -0.5963, -0.4472, 0.3333, -0.2981, 0.8944});
  const double sign = analysis.v.col(0).dot(printedV.col(0)) < 0 ? -1.0 : 1.0;
  expectMatrixPrinted(sign * analysis.v.col(0), printedV.col(0));
  const Eigen::MatrixXd nullBook = printedV.rightCols(2);
  const Eigen::MatrixXd nullOurs = analysis.nullSpaceBasis;
  ASSERT_EQ(nullOurs.cols(), 2);
  // Four printed decimals carry up to 5e-5 per entry into each product term.
  const Eigen::MatrixXd difference =
      nullOurs * nullOurs.transpose() - nullBook * nullBook.transpose();
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 2e-4);

  // Eq. 2.29-2.31.
  PseudoInverseOptions keep;
  keep.keepMatrices = true;
  const PseudoInverseResult result = PseudoInverseSolver(keep).solve(jacobian, kDesiredVelocity);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.rank, 1);
  EXPECT_TRUE(result.metSingularity);
  EXPECT_NEAR(1.0 / result.singularValues[0], 0.6667, kPrinted);  // sigma* (1,1)
  expectMatrixPrinted(result.pseudoInverse,
                      mat(3, 2, {0.4444, 0.0000, -0.4444, 0.0000, -0.2222, 0.0000}));
  expectMatrixPrinted(pseudoInverseFromAnalysis(analysis), result.pseudoInverse);
  // Eq. 2.32.
  expectMatrixPrinted(result.jointRates, vec({0.2222, -0.2222, -0.1111}));
}

TEST(Example2_2, SingularPostureDefeatsTheRowRankFormula) {
  const Eigen::MatrixXd jacobian = endEffectorJacobian(prrArm(), kSingularPosture);
  const RowRankResult result = RowRankPseudoInverseSolver().solve(jacobian, kDesiredVelocity);
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
  EXPECT_FALSE(result.message.empty());
  ASSERT_EQ(result.jointRates.size(), 3);
  EXPECT_TRUE(result.jointRates.allFinite());
  EXPECT_EQ(result.jointRates.norm(), 0.0);
}

TEST(Example2_3, AugmentedJacobianWithOrientationTask) {
  const ArmModel arm = prrArm();
  const Eigen::MatrixXd jacobian = endEffectorJacobian(arm, kRegularPosture);
  TaskBlock orientation;
  OrientationTask(kPi / 12).evaluate(arm, kRegularPosture, {}, orientation);
  // Eq. 2.38.
  expectMatrixPrinted(orientation.jacobian, mat(1, 3, {0, 1, 1}));

  AugmentedJacobianOptions keep;
  keep.keepMatrices = true;
  const AugmentedJacobianResult result =
      AugmentedJacobianSolver(keep).solve(jacobian, kDesiredVelocity, orientation);
  ASSERT_TRUE(result.ok()) << result.message;
  // Eq. 2.39 at the posture.
  expectMatrixPrinted(result.augmentedJacobian,
                      mat(3, 3, {1.0000, -0.6124, -0.4830, 0.0000, 0.6124, 0.1294, 0, 1, 1}));
  // Eq. 2.40. Erratum E3: entry (1,2) is printed 0.2979; the inverse of Eq. 2.39 has
  // 0.2679 there (= -entry (2,3), as the structure of J_a^-1 requires).
  expectMatrixPrinted(result.inverse,
                      mat(3, 3, {1, 0.2679, 0.4483, 0, 2.0706, -0.2679, 0, -2.0706, 1.2679}));
  // Eq. 2.42. Erratum E4: the book prints -0.7010 for q2-dot; J_a^-1 y-dot gives -0.0701.
  expectMatrixPrinted(result.jointRates, vec({0.6174, -0.0701, 0.3319}));
  EXPECT_LT(result.taskError.norm(), 1e-12);
  EXPECT_LT(result.extraError.norm(), 1e-12);
}

TEST(Example2_4, DampedLeastSquaresAtTheRegularPosture) {
  const Eigen::MatrixXd jacobian = endEffectorJacobian(prrArm(), kRegularPosture);
  expectMatrixPrinted(jacobian, mat(2, 3, {1.0000, -0.6124, -0.4830, 0.0000, 0.6124, 0.1294}));
  DampedLeastSquaresOptions options;
  options.lambda = 0.1;
  const DampedLeastSquaresResult result =
      DampedLeastSquaresSolver(options).solve(jacobian, kDesiredVelocity);
  ASSERT_TRUE(result.ok());
  expectMatrixPrinted(result.jointRates, vec({0.4379, 0.0239, -0.1498}));  // Eq. 2.50
  expectMatrixPrinted(result.taskError, vec({-0.0044, -0.0048}));          // Eq. 2.51
}

TEST(Example2_4, DampedLeastSquaresAtTheSingularPosture) {
  const Eigen::MatrixXd jacobian = endEffectorJacobian(prrArm(), kSingularPosture);
  expectMatrixPrinted(jacobian, mat(2, 3, {1.0000, -1.0000, -0.5000, 0.0000, 0.0000, 0.0000}));
  DampedLeastSquaresOptions options;
  options.lambda = 0.1;
  const DampedLeastSquaresResult result =
      DampedLeastSquaresSolver(options).solve(jacobian, kDesiredVelocity);
  ASSERT_TRUE(result.ok());
  expectMatrixPrinted(result.jointRates, vec({0.2212, -0.2212, -0.1106}));  // Eq. 2.53
  expectMatrixPrinted(result.taskError, vec({-0.0022, 0.0000}));            // Eq. 2.54

  // "The method would not result in a solution if lambda was assumed to be zero."
  options.lambda = 0.0;
  const DampedLeastSquaresResult undamped =
      DampedLeastSquaresSolver(options).solve(jacobian, kDesiredVelocity);
  EXPECT_EQ(undamped.status, SolveStatus::SingularMatrix);
  EXPECT_TRUE(undamped.jointRates.allFinite());
}

// Example 2.5: main task three times as important as the orientation task and 30 times as
// important as singularity avoidance (Eq. 2.60).
ConfigurationControlResult solveExample2_5(const Eigen::VectorXd& q) {
  const ArmModel arm = prrArm();
  TaskBlock orientation;
  OrientationTask(kPi / 12, 1.0).evaluate(arm, q, {}, orientation);
  ConfigurationControlOptions options;
  options.mainWeights = vec({3, 3});
  options.dampingWeights = vec({0.1, 0.1, 0.1});
  return ConfigurationControlSolver(options).solve(endEffectorJacobian(arm, q), kDesiredVelocity,
                                                   orientation);
}

TEST(Example2_5, ConfigurationControlAtTheRegularPosture) {
  // Printed as part "(b)" although it is part (a) (erratum T7).
  const ConfigurationControlResult result = solveExample2_5(kRegularPosture);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.activeTaskRows, 1);
  expectMatrixPrinted(result.jointRates, vec({0.5764, -0.0283, 0.2338}));  // Eq. 2.61
  expectMatrixPrinted(result.taskError, vec({-0.0192, 0.0129}));           // Eq. 2.62
  expectMatrixPrinted(result.extraError, vec({-0.0562}));                  // Eq. 2.63
}

TEST(Example2_5, ConfigurationControlAtTheSingularPosture) {
  const ConfigurationControlResult result = solveExample2_5(kSingularPosture);
  ASSERT_TRUE(result.ok());
  expectMatrixPrinted(result.jointRates, vec({0.5669, -0.0373, 0.2461}));  // Eq. 2.64
  expectMatrixPrinted(result.taskError, vec({-0.0189, 0.0000}));           // Eq. 2.65
  expectMatrixPrinted(result.extraError, vec({-0.0530}));                  // Eq. 2.66
}

}  // namespace
}  // namespace redlab
