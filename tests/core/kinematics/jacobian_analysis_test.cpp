// SVD analysis of Jacobians (range, null space, rank, pseudo-inverse) on random arms at regular
// and exactly singular postures, and the singular-value maps of Eq. 2.48.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "matrix_assertions.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using samples::matricesNear;
using samples::maxAbs;
using samples::PostureSample;

/// Regular samples in both task spaces followed by all singular samples.
std::vector<PostureSample> allSamples() {
  std::vector<PostureSample> all = samples::regularSamples(TaskSpace::Position);
  for (const PostureSample& s : samples::regularSamples(TaskSpace::PositionOrientation))
    all.push_back(s);
  for (const PostureSample& s : samples::singularSamples())
    all.push_back(s);
  return all;
}

std::string describe(const PostureSample& sample) {
  return sample.label + (sample.space == TaskSpace::Position ? ", position" : ", pose");
}

using checks::identity;

// --- Rank, range and null space -------------------------------------------------------------

TEST(AnalyzeJacobian, RankIsTheOneGeometryPredicts) {
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const JacobianAnalysis analysis = analyzeJacobian(sample.jacobian());
    EXPECT_EQ(analysis.rank, sample.rank)
        << "singular values " << analysis.singularValues.transpose();
  }
}

TEST(AnalyzeJacobian, SingularValuesAreSortedNonNegativeAndReconstructJ) {
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd jacobian = sample.jacobian();
    const JacobianAnalysis analysis = analyzeJacobian(jacobian);
    const Eigen::VectorXd& sigma = analysis.singularValues;
    ASSERT_EQ(sigma.size(), std::min(jacobian.rows(), jacobian.cols()));
    EXPECT_GE(sigma.minCoeff(), 0.0);
    for (int i = 1; i < sigma.size(); ++i)
      EXPECT_LE(sigma[i], sigma[i - 1]);
    Eigen::MatrixXd sigmaMatrix = Eigen::MatrixXd::Zero(jacobian.rows(), jacobian.cols());
    sigmaMatrix.diagonal() = sigma;
    EXPECT_TRUE(matricesNear(analysis.u * sigmaMatrix * analysis.v.transpose(), jacobian,
                             1e-12 * std::max(1.0, sigma[0])));
    EXPECT_TRUE(
        matricesNear(analysis.u.transpose() * analysis.u, identity(jacobian.rows()), 1e-12));
    EXPECT_TRUE(
        matricesNear(analysis.v.transpose() * analysis.v, identity(jacobian.cols()), 1e-12));
  }
}

TEST(AnalyzeJacobian, NullSpaceBasisIsAnOrthonormalBasisOfTheNullSpace) {
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd jacobian = sample.jacobian();
    const JacobianAnalysis analysis = analyzeJacobian(jacobian);
    const Eigen::MatrixXd& basis = analysis.nullSpaceBasis;
    const Eigen::Index n = jacobian.cols();
    ASSERT_EQ(basis.rows(), n);
    ASSERT_EQ(basis.cols(), n - sample.rank);
    EXPECT_TRUE(matricesNear(basis.transpose() * basis, identity(basis.cols()), 1e-12));
    EXPECT_LE(maxAbs(jacobian * basis), 1e-12 * std::max(1.0, maxAbs(jacobian)));
  }
}

TEST(AnalyzeJacobian, NullSpaceAndRowSpaceTogetherSpanTheJointSpace) {
  // Every joint rate splits into a part J^+ J q-dot and a null-space part N N^T q-dot.
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd jacobian = sample.jacobian();
    const JacobianAnalysis analysis = analyzeJacobian(jacobian);
    const Eigen::MatrixXd& basis = analysis.nullSpaceBasis;
    const Eigen::MatrixXd sum =
        pseudoInverseFromAnalysis(analysis) * jacobian + basis * basis.transpose();
    EXPECT_TRUE(matricesNear(sum, identity(jacobian.cols()), 1e-10));
  }
}

TEST(AnalyzeJacobian, RangeBasisIsAnOrthonormalBasisOfTheColumnSpace) {
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd jacobian = sample.jacobian();
    const JacobianAnalysis analysis = analyzeJacobian(jacobian);
    const Eigen::MatrixXd& basis = analysis.rangeBasis;
    ASSERT_EQ(basis.rows(), jacobian.rows());
    ASSERT_EQ(basis.cols(), sample.rank);
    EXPECT_TRUE(matricesNear(basis.transpose() * basis, identity(basis.cols()), 1e-12));
    // Projecting the columns of J onto the basis leaves them unchanged: R(J) lies in span(basis),
    // and as both have dimension rank they are the same space.
    const double scale = std::max(1.0, maxAbs(jacobian));
    EXPECT_TRUE(matricesNear(basis * (basis.transpose() * jacobian), jacobian, 1e-12 * scale));
    // Each basis vector is J of some joint rate: basis = J (J^+ basis).
    EXPECT_TRUE(
        matricesNear(jacobian * (pseudoInverseFromAnalysis(analysis) * basis), basis, 1e-10));
  }
}

TEST(AnalyzeJacobian, ToleranceIsDefaultUnlessGiven) {
  for (const PostureSample& sample : samples::regularSamples(TaskSpace::PositionOrientation)) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd jacobian = sample.jacobian();
    const JacobianAnalysis analysis = analyzeJacobian(jacobian);
    const Eigen::VectorXd& sigma = analysis.singularValues;
    const double expected = static_cast<double>(std::max(jacobian.rows(), jacobian.cols())) *
                            sigma[0] * std::numeric_limits<double>::epsilon();
    EXPECT_DOUBLE_EQ(defaultRankTolerance(sigma, static_cast<int>(jacobian.rows()),
                                          static_cast<int>(jacobian.cols())),
                     expected);
    EXPECT_DOUBLE_EQ(analysis.tolerance, expected);
    // A tolerance between sigma_2 and sigma_3 drops the smallest direction.
    const double between = std::sqrt(sigma[1] * sigma[2]);
    const JacobianAnalysis coarse = analyzeJacobian(jacobian, between);
    EXPECT_EQ(coarse.tolerance, between);
    EXPECT_EQ(coarse.rank, 2);
    EXPECT_EQ(coarse.nullSpaceBasis.cols(), jacobian.cols() - 2);
    EXPECT_EQ(coarse.rangeBasis.cols(), 2);
  }
}

TEST(AnalyzeJacobian, ConditionNumberAndManipulability) {
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const JacobianAnalysis analysis = analyzeJacobian(sample.jacobian());
    const Eigen::VectorXd& sigma = analysis.singularValues;
    EXPECT_NEAR(analysis.manipulability, sigma.prod(), 1e-12 * std::max(1.0, sigma.prod()));
    if (sample.rank == sigma.size()) {
      EXPECT_NEAR(analysis.conditionNumber, sigma[0] / sigma[sigma.size() - 1],
                  1e-12 * analysis.conditionNumber);
      EXPECT_GE(analysis.conditionNumber, 1.0);
    } else {
      EXPECT_EQ(analysis.conditionNumber, std::numeric_limits<double>::infinity());
      EXPECT_LE(analysis.manipulability, 1e-12);
    }
  }
}

// --- The pseudo-inverse ---------------------------------------------------------------------

TEST(PseudoInverseFromAnalysis, SatisfiesTheFourMoorePenroseConditions) {
  for (const PostureSample& sample : allSamples()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::MatrixXd p = pseudoInverseFromAnalysis(analyzeJacobian(j));
    ASSERT_EQ(p.rows(), j.cols());
    ASSERT_EQ(p.cols(), j.rows());
    const double jScale = std::max(1.0, maxAbs(j));
    const double pScale = std::max(1.0, maxAbs(p));
    EXPECT_TRUE(matricesNear(j * p * j, j, 1e-10 * jScale)) << "J P J = J";
    EXPECT_TRUE(matricesNear(p * j * p, p, 1e-10 * pScale)) << "P J P = P";
    const Eigen::MatrixXd jp = j * p;
    const Eigen::MatrixXd pj = p * j;
    EXPECT_TRUE(matricesNear(jp.transpose(), jp, 1e-10)) << "(J P)^T = J P";
    EXPECT_TRUE(matricesNear(pj.transpose(), pj, 1e-10)) << "(P J)^T = P J";
  }
}

TEST(PseudoInverseFromAnalysis, IsEq2_18AtFullRowRank) {
  for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation}) {
    for (const PostureSample& sample : samples::regularSamples(space)) {
      SCOPED_TRACE(describe(sample));
      const Eigen::MatrixXd j = sample.jacobian();
      const Eigen::MatrixXd rowRank = j.transpose() * (j * j.transpose()).inverse();
      EXPECT_TRUE(matricesNear(pseudoInverseFromAnalysis(analyzeJacobian(j)), rowRank,
                               1e-10 * std::max(1.0, maxAbs(rowRank))));
    }
  }
}

TEST(PseudoInverseFromAnalysis, OfTheSingularPrrPostureKeepsOnlyTheFirstRow) {
  // Example 2.2 (b): the second row of J_e vanishes, so J^+ has a zero second column and its
  // first column is J_e's first row divided by its squared norm.
  Eigen::VectorXd q(3);
  q << 0.25, kPi / 2, 0.0;
  const Eigen::MatrixXd j = endEffectorJacobian(prrArm(), q);
  const Eigen::MatrixXd p = pseudoInverseFromAnalysis(analyzeJacobian(j));
  const Eigen::VectorXd firstRow = j.row(0).transpose();
  EXPECT_TRUE(matricesNear(p.col(0), firstRow / firstRow.squaredNorm(), 1e-12));
  EXPECT_LE(p.col(1).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PseudoInverseFromAnalysis, OfAZeroMatrixIsZero) {
  const JacobianAnalysis analysis = analyzeJacobian(Eigen::MatrixXd::Zero(2, 5));
  EXPECT_EQ(analysis.rank, 0);
  EXPECT_EQ(analysis.nullSpaceBasis.cols(), 5);
  EXPECT_EQ(analysis.rangeBasis.cols(), 0);
  EXPECT_TRUE(samples::allZero(pseudoInverseFromAnalysis(analysis)));
}

// --- A check of the geometry behind the singular samples ------------------------------------

TEST(StretchedArm, ASlideAfterTheFirstRevoluteJointKeepsFullPositionRank) {
  // Stretched straight, the revolute columns are normal to the arm and a slide along the arm
  // supplies the other direction, so such an arm is not singular; singularSamples() relies on
  // arms without such a slide.
  for (int n = 3; n <= 30; ++n) {
    std::vector<JointType> types(n, JointType::Revolute);
    types[n - 1] = JointType::Prismatic;
    const ArmModel arm = samples::randomArmWithTypes(300u + n, types);
    const Eigen::VectorXd q = samples::stretchedPosture(arm, 300u + n, 0.7);
    EXPECT_EQ(analyzeJacobian(endEffectorJacobian(arm, q)).rank, 2) << "n = " << n;
  }
}

// --- Eq. 2.48 -------------------------------------------------------------------------------

std::vector<double> sigmaSweep() {
  std::vector<double> sweep;
  for (double sigma = 1e-8; sigma < 1e4; sigma *= 1.7)
    sweep.push_back(sigma);
  return sweep;
}

TEST(SingularValueMap, ExactIsTheReciprocalAndDampedIsEq2_48) {
  for (double lambda : {0.0, 1e-3, 0.1, 1.0, 7.5}) {
    for (double sigma : sigmaSweep()) {
      const SingularValueMap map = singularValueMap(sigma, lambda);
      EXPECT_DOUBLE_EQ(map.exact, 1.0 / sigma);
      EXPECT_DOUBLE_EQ(map.damped, sigma / (sigma * sigma + lambda * lambda));
    }
  }
}

TEST(SingularValueMap, DampedNeverExceedsTheBoundAndReachesItAtSigmaEqualLambda) {
  for (double lambda : {1e-4, 1e-2, 0.1, 1.0, 3.0}) {
    const double bound = dampedGainBound(lambda);
    EXPECT_DOUBLE_EQ(bound, 1.0 / (2.0 * lambda));
    for (double sigma : sigmaSweep())
      EXPECT_LE(singularValueMap(sigma, lambda).damped, bound * (1.0 + 1e-15)) << sigma;
    EXPECT_DOUBLE_EQ(singularValueMap(lambda, lambda).damped, bound);
  }
}

TEST(SingularValueMap, DampedNeverExceedsExact) {
  for (double lambda : {1e-4, 0.1, 2.0})
    for (double sigma : sigmaSweep()) {
      const SingularValueMap map = singularValueMap(sigma, lambda);
      EXPECT_LE(map.damped, map.exact);
    }
}

TEST(SingularValueMap, DampedTendsToExactAsLambdaVanishes) {
  for (double sigma : {1e-3, 0.05, 1.0, 40.0}) {
    double previousError = std::numeric_limits<double>::infinity();
    for (double lambda : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
      const SingularValueMap map = singularValueMap(sigma, lambda);
      const double relativeError = std::abs(map.damped - map.exact) / map.exact;
      EXPECT_LT(relativeError, previousError) << "sigma " << sigma << ", lambda " << lambda;
      previousError = relativeError;
    }
    EXPECT_LT(previousError, 1e-5) << "sigma " << sigma;
    EXPECT_DOUBLE_EQ(singularValueMap(sigma, 0.0).damped, singularValueMap(sigma, 0.0).exact);
  }
}

TEST(SingularValueMap, ZeroSigmaIsInfiniteExactlyAndZeroDamped) {
  for (double lambda : {0.0, 1e-6, 0.1, 2.0}) {
    const SingularValueMap map = singularValueMap(0.0, lambda);
    EXPECT_EQ(map.exact, std::numeric_limits<double>::infinity());
    EXPECT_EQ(map.damped, 0.0);
  }
}

TEST(DampedGainBound, IsInfiniteWithoutDamping) {
  EXPECT_EQ(dampedGainBound(0.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace redlab
