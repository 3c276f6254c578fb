// Joint-range costs for gradient projection (Eq. 2.21, 2.85-2.93): values against the book's
// formulas, gradients against finite differences, the p-norm's approach to the infinity norm
// and the single-joint case of Example 2.8.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/methods/costs.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using samples::centralDifference;
using samples::matricesNear;
using samples::maxAbs;
using samples::randomVector;

using checks::kNaN;

/// Random centres in [-1, 1], ranges in [0.1, 2]; with `withGain` a random K in [0.2, 2] with
/// every fourth joint switched off (K_ii = 0), else no K (all ones).
JointRangeWeights randomWeights(std::mt19937& rng, int n, bool withGain) {
  JointRangeWeights weights;
  weights.centre = randomVector(rng, n, -1.0, 1.0);
  weights.range = randomVector(rng, n, 0.1, 2.0);
  if (withGain) {
    weights.gain = randomVector(rng, n, 0.2, 2.0);
    for (int i = 0; i < n; i += 4)
      weights.gain[i] = 0.0;
  }
  return weights;
}

/// A posture inside the ranges with every |q_i - q_ci| >= 0.02 Delta q_i, away from the kinks.
Eigen::VectorXd postureAwayFromKinks(std::mt19937& rng, const JointRangeWeights& weights) {
  Eigen::VectorXd q(weights.centre.size());
  for (int i = 0; i < q.size(); ++i) {
    double u = 0.0;
    while (std::abs(u) < 0.02)
      u = samples::uniform(rng, -0.5, 0.5);
    q[i] = weights.centre[i] + u * weights.range[i];
  }
  return q;
}

/// y = K (q - q_c) / Delta q, the normalised joint offsets of Eq. 2.89.
Eigen::VectorXd normalisedOffsets(const JointRangeWeights& weights, const Eigen::VectorXd& q) {
  Eigen::VectorXd y = (q - weights.centre).cwiseQuotient(weights.range);
  if (weights.gain.size())
    y = y.cwiseProduct(weights.gain);
  return y;
}

Eigen::VectorXd gradientOf(const CostFunction& cost, const Eigen::VectorXd& q) {
  Eigen::VectorXd g;
  cost.gradient(q, g);
  return g;
}

/// Central differences of the cost's value, as a column vector.
Eigen::VectorXd numericGradient(const CostFunction& cost, const Eigen::VectorXd& q) {
  const Eigen::MatrixXd row = centralDifference(
      [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, cost.value(x)); }, q,
      1e-6);
  return row.transpose();
}

double gradientTolerance(const Eigen::VectorXd& gradient) {
  return 1e-7 * std::max(1.0, maxAbs(gradient));
}

JointRangeWeights threeJoints() {
  JointRangeWeights weights;
  weights.centre = Eigen::Vector3d(0.0, 0.1, -0.2);
  weights.range = Eigen::Vector3d(1.0, 0.5, 2.0);
  return weights;
}

// --- Quadratic cost (Eq. 2.85) --------------------------------------------------------------

TEST(QuadraticJointRangeCost, ValueIsTheSumOfSquaredNormalisedOffsets) {
  std::mt19937 rng(1);
  for (int n = 3; n <= 30; ++n) {
    for (bool withGain : {false, true}) {
      const JointRangeWeights weights = randomWeights(rng, n, withGain);
      const QuadraticJointRangeCost cost(weights);
      const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
      EXPECT_NEAR(cost.value(q), normalisedOffsets(weights, q).squaredNorm(), 1e-12);
      EXPECT_EQ(cost.value(weights.centre), 0.0);
    }
  }
}

TEST(QuadraticJointRangeCost, GradientMatchesCentralDifferences) {
  std::mt19937 rng(2);
  for (int n = 3; n <= 30; ++n) {
    for (bool withGain : {false, true}) {
      SCOPED_TRACE("n = " + std::to_string(n) + (withGain ? ", with K" : ", without K"));
      const JointRangeWeights weights = randomWeights(rng, n, withGain);
      const QuadraticJointRangeCost cost(weights);
      for (int trial = 0; trial < 3; ++trial) {
        const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
        const Eigen::VectorXd analytic = gradientOf(cost, q);
        ASSERT_EQ(analytic.size(), n);
        EXPECT_TRUE(matricesNear(analytic, numericGradient(cost, q), gradientTolerance(analytic)));
      }
    }
  }
}

TEST(QuadraticJointRangeCost, GradientVanishesAtTheCentresAndForSwitchedOffJoints) {
  std::mt19937 rng(3);
  const JointRangeWeights weights = randomWeights(rng, 12, true);
  const QuadraticJointRangeCost cost(weights);
  EXPECT_TRUE(samples::allZero(gradientOf(cost, weights.centre)));
  const Eigen::VectorXd g = gradientOf(cost, postureAwayFromKinks(rng, weights));
  for (int i = 0; i < 12; i += 4)
    EXPECT_EQ(g[i], 0.0) << i;
}

// --- p-norm cost (Eq. 2.86-2.89) ------------------------------------------------------------

TEST(PNormJointRangeCost, ValueIsThePNormOfTheNormalisedOffsets) {
  std::mt19937 rng(4);
  for (double p : {1.0, 2.0, 3.5, 6.0}) {
    for (int n = 3; n <= 30; n += 3) {
      for (bool withGain : {false, true}) {
        const JointRangeWeights weights = randomWeights(rng, n, withGain);
        const PNormJointRangeCost cost(weights, p);
        EXPECT_EQ(cost.p(), p);
        const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
        const Eigen::VectorXd y = normalisedOffsets(weights, q);
        const double expected = std::pow(y.cwiseAbs().array().pow(p).sum(), 1.0 / p);
        EXPECT_NEAR(cost.value(q), expected, 1e-12 * std::max(1.0, expected));
      }
    }
  }
}

TEST(PNormJointRangeCost, GradientMatchesCentralDifferences) {
  std::mt19937 rng(6);
  for (double p : {2.0, 6.0}) {
    for (int n = 3; n <= 30; ++n) {
      for (bool withGain : {false, true}) {
        SCOPED_TRACE("p = " + std::to_string(p) + ", n = " + std::to_string(n) +
                     (withGain ? ", with K" : ", without K"));
        const JointRangeWeights weights = randomWeights(rng, n, withGain);
        const PNormJointRangeCost cost(weights, p);
        for (int trial = 0; trial < 3; ++trial) {
          const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
          const Eigen::VectorXd analytic = gradientOf(cost, q);
          ASSERT_EQ(analytic.size(), n);
          EXPECT_TRUE(
              matricesNear(analytic, numericGradient(cost, q), gradientTolerance(analytic)));
        }
      }
    }
  }
}

TEST(PNormJointRangeCost, OneNormGradientMatchesCentralDifferencesAwayFromKinks) {
  std::mt19937 rng(7);
  for (int n = 3; n <= 30; n += 3) {
    const JointRangeWeights weights = randomWeights(rng, n, true);
    const PNormJointRangeCost cost(weights, 1.0);
    const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
    const Eigen::VectorXd analytic = gradientOf(cost, q);
    EXPECT_TRUE(matricesNear(analytic, numericGradient(cost, q), gradientTolerance(analytic)));
  }
}

TEST(PNormJointRangeCost, LargePApproachesTheInfinityNormOfEq2_86) {
  std::mt19937 rng(8);
  for (int n = 3; n <= 30; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const JointRangeWeights weights = randomWeights(rng, n, false);
    const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
    const double infinityNorm = normalisedOffsets(weights, q).cwiseAbs().maxCoeff();
    double previous = std::numeric_limits<double>::infinity();
    for (double p : {2.0, 6.0, 20.0, 60.0, 200.0}) {
      const double value = PNormJointRangeCost(weights, p).value(q);
      // ||y||_inf <= ||y||_p <= n^(1/p) ||y||_inf, and ||y||_p does not grow with p.
      EXPECT_GE(value, infinityNorm * (1.0 - 1e-14)) << "p = " << p;
      EXPECT_LE(value, std::pow(n, 1.0 / p) * infinityNorm * (1.0 + 1e-14)) << "p = " << p;
      EXPECT_LE(value, previous * (1.0 + 1e-14)) << "p = " << p;
      previous = value;
    }
    EXPECT_LT(previous / infinityNorm - 1.0, 0.02);
  }
}

TEST(PNormJointRangeCost, LargePGradientPointsAtTheJointFarthestFromItsCentre) {
  // Joint 3 is at 0.45 of its range from the centre, the others at most 0.3: for large p the
  // gradient tends to that of the infinity norm, sgn(y_3) K_33 / Delta q_3 on joint 3 alone.
  std::mt19937 rng(9);
  const int n = 8;
  JointRangeWeights weights = randomWeights(rng, n, false);
  Eigen::VectorXd q = weights.centre + 0.3 * randomVector(rng, n).cwiseProduct(weights.range);
  q[3] = weights.centre[3] - 0.45 * weights.range[3];
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(n);
  expected[3] = -1.0 / weights.range[3];
  EXPECT_TRUE(matricesNear(gradientOf(PNormJointRangeCost(weights, 200.0), q), expected, 1e-12));
}

TEST(PNormJointRangeCost, AtTheCentresEachEntryIsTheRightSidedDerivative) {
  // Phi = 0 at q = q_c; Eq. 2.93 takes the branch q_i >= q_ci there.
  std::mt19937 rng(10);
  const double h = 1e-7;
  for (double p : {1.0, 2.0, 6.0}) {
    for (bool withGain : {false, true}) {
      JointRangeWeights weights = randomWeights(rng, 9, withGain);
      if (withGain)
        weights.gain[5] = -weights.gain[5];  // a negative K_ii: |K_ii| counts
      const PNormJointRangeCost cost(weights, p);
      const Eigen::VectorXd g = gradientOf(cost, weights.centre);
      for (int i = 0; i < 9; ++i) {
        Eigen::VectorXd right = weights.centre;
        right[i] += h;
        EXPECT_NEAR(g[i], (cost.value(right) - cost.value(weights.centre)) / h, 1e-6)
            << "p = " << p << ", joint " << i;
        EXPECT_GE(g[i], 0.0);
      }
    }
  }
}

// --- Example 2.8 ----------------------------------------------------------------------------

/// The cost of Example 2.8: only joint 2 takes part, K_22 = 0.01, q_c2 = 0, Delta q_2 = 0.2.
PNormJointRangeCost example2_8Cost() {
  JointRangeWeights weights;
  weights.centre = Eigen::Vector3d::Zero();
  weights.range = Eigen::Vector3d(1.0, 0.2, 1.0);
  weights.gain = Eigen::Vector3d(0.0, 0.01, 0.0);
  return PNormJointRangeCost(weights, 2.0);
}

using samples::posture;

TEST(Example2_8, CostIsEq2_91) {
  const PNormJointRangeCost cost = example2_8Cost();
  for (double q2 : {-0.1, -0.03, 0.0, 0.02, 0.1}) {
    EXPECT_NEAR(cost.value(posture(0.4, q2, -1.2)), 0.01 * std::abs(q2) / 0.2, 1e-15) << q2;
  }
}

TEST(Example2_8, GradientIsPlusK22OverRangeAboveTheCentre) {
  const PNormJointRangeCost cost = example2_8Cost();
  for (double q2 : {1e-9, 0.01, 0.05, 0.1}) {
    EXPECT_TRUE(
        matricesNear(gradientOf(cost, posture(0.3, q2, 0.7)), posture(0.0, 0.05, 0.0), 1e-15))
        << q2;
  }
}

TEST(Example2_8, GradientIsMinusK22OverRangeBelowTheCentre) {
  const PNormJointRangeCost cost = example2_8Cost();
  for (double q2 : {-1e-9, -0.01, -0.05, -0.1}) {
    EXPECT_TRUE(
        matricesNear(gradientOf(cost, posture(-0.2, q2, 1.1)), posture(0.0, -0.05, 0.0), 1e-15))
        << q2;
  }
}

TEST(Example2_8, GradientAtTheCentreTakesTheBranchQ2AtLeastQc2) {
  const PNormJointRangeCost cost = example2_8Cost();
  EXPECT_TRUE(
      matricesNear(gradientOf(cost, posture(0.0, 0.0, 0.0)), posture(0.0, 0.05, 0.0), 1e-15));
  EXPECT_TRUE(
      matricesNear(gradientOf(cost, posture(0.8, 0.0, -2.0)), posture(0.0, 0.05, 0.0), 1e-15));
}

TEST(Example2_8, SecondaryVectorIsEq2_92) {
  // v = -grad Phi = [0, -dPhi/dq2, 0] with gain 1.
  const PNormJointRangeCost cost = example2_8Cost();
  Eigen::VectorXd v;
  gradientProjectionVector(cost, posture(0.0, 0.04, 0.0), 1.0, v);
  EXPECT_TRUE(matricesNear(v, posture(0.0, -0.05, 0.0), 1e-15));
  gradientProjectionVector(cost, posture(0.0, -0.04, 0.0), 1.0, v);
  EXPECT_TRUE(matricesNear(v, posture(0.0, 0.05, 0.0), 1e-15));
}

// --- Gradient projection (Eq. 2.21) ---------------------------------------------------------

TEST(GradientProjectionVector, IsMinusGainTimesTheGradient) {
  std::mt19937 rng(11);
  for (int n = 3; n <= 30; n += 3) {
    const JointRangeWeights weights = randomWeights(rng, n, true);
    const QuadraticJointRangeCost quadratic(weights);
    const PNormJointRangeCost pNorm(weights, 6.0);
    const LambdaCost custom(
        "sum of cubes", [](const Eigen::VectorXd& q) { return q.array().cube().sum(); },
        [](const Eigen::VectorXd& q, Eigen::VectorXd& g) { g = 3.0 * q.array().square(); });
    const Eigen::VectorXd q = postureAwayFromKinks(rng, weights);
    for (const CostFunction* cost :
         {static_cast<const CostFunction*>(&quadratic), static_cast<const CostFunction*>(&pNorm),
          static_cast<const CostFunction*>(&custom)}) {
      for (double gain : {0.0, 0.5, 3.0}) {
        Eigen::VectorXd v = Eigen::VectorXd::Constant(2, 99.0);  // wrong size on purpose
        gradientProjectionVector(*cost, q, gain, v);
        EXPECT_TRUE(matricesNear(v, -gain * gradientOf(*cost, q), 0.0))
            << cost->name() << ", gain " << gain;
      }
    }
  }
}

TEST(LambdaCost, ForwardsNameValueAndGradient) {
  const LambdaCost cost(
      "squared norm", [](const Eigen::VectorXd& q) { return q.squaredNorm(); },
      [](const Eigen::VectorXd& q, Eigen::VectorXd& g) { g = 2.0 * q; });
  const Eigen::VectorXd q = posture(0.5, -1.0, 2.0);
  EXPECT_EQ(cost.name(), "squared norm");
  EXPECT_DOUBLE_EQ(cost.value(q), 5.25);
  EXPECT_TRUE(matricesNear(gradientOf(cost, q), numericGradient(cost, q), 1e-7));
}

// --- Bad input ------------------------------------------------------------------------------

TEST(PNormJointRangeCost, DefaultPIsSix) {
  EXPECT_EQ(PNormJointRangeCost(threeJoints()).p(), 6.0);
}

TEST(JointRangeCosts, ConstructorsAcceptValidWeights) {
  EXPECT_NO_THROW(QuadraticJointRangeCost{threeJoints()});
  EXPECT_NO_THROW((PNormJointRangeCost{threeJoints(), 1.0}));
  JointRangeWeights withGain = threeJoints();
  withGain.gain = Eigen::Vector3d(0.0, 1.0, 2.0);
  EXPECT_NO_THROW(QuadraticJointRangeCost{withGain});
  EXPECT_NO_THROW((PNormJointRangeCost{withGain, 6.0}));
}

TEST(JointRangeCosts, ConstructorsRejectARangeThatIsNotPositive) {
  for (double range : {0.0, -0.3, kNaN}) {
    JointRangeWeights weights = threeJoints();
    weights.range[1] = range;
    EXPECT_THROW(QuadraticJointRangeCost{weights}, std::invalid_argument) << range;
    EXPECT_THROW((PNormJointRangeCost{weights, 2.0}), std::invalid_argument) << range;
  }
}

TEST(JointRangeCosts, ConstructorsRejectSizeMismatches) {
  JointRangeWeights shortCentre = threeJoints();
  shortCentre.centre = Eigen::Vector2d::Zero();
  JointRangeWeights shortGain = threeJoints();
  shortGain.gain = Eigen::Vector2d::Ones();
  for (const JointRangeWeights& weights : {shortCentre, shortGain}) {
    EXPECT_THROW(QuadraticJointRangeCost{weights}, std::invalid_argument);
    EXPECT_THROW((PNormJointRangeCost{weights, 2.0}), std::invalid_argument);
  }
}

TEST(JointRangeCosts, ConstructorsRejectNonFiniteValues) {
  JointRangeWeights badCentre = threeJoints();
  badCentre.centre[0] = kNaN;
  JointRangeWeights badGain = threeJoints();
  badGain.gain = Eigen::Vector3d(1.0, std::numeric_limits<double>::infinity(), 1.0);
  for (const JointRangeWeights& weights : {badCentre, badGain}) {
    EXPECT_THROW(QuadraticJointRangeCost{weights}, std::invalid_argument);
    EXPECT_THROW((PNormJointRangeCost{weights, 2.0}), std::invalid_argument);
  }
}

TEST(PNormJointRangeCost, RejectsPBelowOne) {
  for (double p : {0.999, 0.5, 0.0, -2.0, kNaN, std::numeric_limits<double>::infinity()})
    EXPECT_THROW((PNormJointRangeCost{threeJoints(), p}), std::invalid_argument) << p;
}

TEST(JointRangeCosts, ValueAndGradientRejectAPostureOfTheWrongSize) {
  const QuadraticJointRangeCost quadratic(threeJoints());
  const PNormJointRangeCost pNorm(threeJoints(), 6.0);
  Eigen::VectorXd g;
  for (const CostFunction* cost :
       {static_cast<const CostFunction*>(&quadratic), static_cast<const CostFunction*>(&pNorm)}) {
    for (const Eigen::VectorXd& q :
         {Eigen::VectorXd(Eigen::Vector2d::Zero()), Eigen::VectorXd(Eigen::Vector4d::Zero())}) {
      EXPECT_THROW(cost->value(q), std::invalid_argument) << cost->name();
      EXPECT_THROW(cost->gradient(q, g), std::invalid_argument) << cost->name();
    }
  }
}

}  // namespace
}  // namespace redlab
