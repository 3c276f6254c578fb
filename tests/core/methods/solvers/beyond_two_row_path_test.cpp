// The closed-form path the five methods beyond chapter 2 take for a J of two rows gives their
// SVD path's answer and that of each method's formula written here with Eigen's JacobiSVD, to
// 1e-10, on seeded R/P arms of n = 3 ... 30: at regular postures, with J made near-singular
// (sigma_min / sigma_max down to 1e-6, across the closed form's 1e-2 limit) and rank-deficient.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "beyond_checks.h"
#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "redlab/methods/solvers/selectively_damped.h"
#include "redlab/methods/solvers/singularity_robust_priority.h"
#include "redlab/methods/solvers/task_priority.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "sample_arms.h"

namespace redlab {
namespace {

constexpr double kAgreement = 1e-10;

// |actual - expected| <= kAgreement max(1, |expected|), entry by entry in the max norm.
::testing::AssertionResult agree(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected) {
  if (actual.size() != expected.size())
    return ::testing::AssertionFailure() << "size " << actual.size() << " vs " << expected.size();
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  const double off = (actual - expected).cwiseAbs().maxCoeff();
  if (off <= kAgreement * scale)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "off by " << off << " at scale " << scale << "\n"
                                       << actual.transpose() << "\nvs\n"
                                       << expected.transpose();
}

// sigma_min / sigma_max given to J; 0 leaves it rank-deficient.
const std::vector<double> kConditions = {-1.0, 0.3, 1.1e-2, 0.9e-2, 1.1e-3, 0.9e-3, 1e-6, 0.0};

// One problem: J of an arm, reshaped to sigma_2 = condition sigma_1 unless condition < 0, a
// task rate and one secondary row c with its rate.
struct PathCase {
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
  TaskBlock extra;
  std::string label;
};

std::vector<PathCase> pathCases() {
  std::vector<PathCase> cases;
  for (int n : beyond::jointCounts()) {
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      const beyond::RandomCase arm = beyond::randomCase(n, seed, 0.0);
      std::mt19937 rng(seed * 31u + static_cast<std::uint32_t>(n));
      for (double condition : kConditions) {
        PathCase c;
        c.jacobian = arm.jacobian;
        if (condition >= 0.0) {
          Eigen::JacobiSVD<Eigen::MatrixXd> svd(arm.jacobian,
                                                Eigen::ComputeThinU | Eigen::ComputeThinV);
          Eigen::Vector2d sigma = svd.singularValues();
          sigma[1] = condition * sigma[0];
          c.jacobian = svd.matrixU() * sigma.asDiagonal() * svd.matrixV().transpose();
        }
        c.taskRate = samples::randomVector(rng, 2, -0.5, 0.5);
        c.extra.resize(1, n);
        c.extra.jacobian.row(0) = samples::randomVector(rng, n, -1.0, 1.0).transpose();
        c.extra.desiredRate[0] = 0.3;
        c.extra.weights[0] = 1.0;
        c.label = "n = " + std::to_string(n) + ", seed " + std::to_string(seed) +
                  ", sigma_min / sigma_max " + std::to_string(condition);
        cases.push_back(c);
      }
    }
  }
  return cases;
}

// The `pinv` tolerance max(rows, cols) sigma_max epsilon, or `scale` for sigma_max.
double pinvTolerance(const Eigen::MatrixXd& a, double scale) {
  return static_cast<double>(std::max(a.rows(), a.cols())) * scale *
         std::numeric_limits<double>::epsilon();
}

// A_lambda = V diag(sigma / (sigma^2 + lambda^2)) U^T; lambda = 0: A^+ over sigma > tolerance.
Eigen::MatrixXd referenceInverse(const Eigen::MatrixXd& a, double lambda, double tolerance = -1.0) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (tolerance < 0.0)
    tolerance = pinvTolerance(a, sigma.size() > 0 ? sigma[0] : 0.0);
  Eigen::VectorXd gains = Eigen::VectorXd::Zero(sigma.size());
  for (int i = 0; i < sigma.size(); ++i) {
    if (lambda > 0.0)
      gains[i] = sigma[i] / (sigma[i] * sigma[i] + lambda * lambda);
    else if (sigma[i] > tolerance)
      gains[i] = 1.0 / sigma[i];
  }
  return svd.matrixV() * gains.asDiagonal() * svd.matrixU().transpose();
}

// I - A^+ A as I - V_r V_r^T over the r directions above the tolerance: the product A^+ A
// would carry the rounding of A^+, 1 / sigma_min times that of A.
Eigen::MatrixXd referenceProjector(const Eigen::MatrixXd& a) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double tolerance = pinvTolerance(a, sigma[0]);
  Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(a.cols(), a.cols());
  for (int i = 0; i < sigma.size(); ++i)
    if (sigma[i] > tolerance)
      projector -= svd.matrixV().col(i) * svd.matrixV().col(i).transpose();
  return projector;
}

// One task-priority method on the closed form (`fast`) and on its SVD path (`general`, which
// keepMatrices selects).
template <typename Solver, typename Options, typename Result>
void solveOnBothPaths(const PathCase& c, double lambda, Result& fast, Result& general) {
  Options options;
  options.lambda = lambda;
  Solver(options).solve(c.jacobian, c.taskRate, c.extra, fast);
  options.keepMatrices = true;
  Solver(options).solve(c.jacobian, c.taskRate, c.extra, general);
}

// The fields both task-priority results share, from the closed form and from the SVD path.
template <typename Result>
void expectSamePriorityAnswer(const Result& fast, const Result& general) {
  EXPECT_TRUE(agree(fast.jointRates, general.jointRates));
  EXPECT_TRUE(agree(fast.particularRate, general.particularRate));
  EXPECT_TRUE(agree(fast.singularValues, general.singularValues));
  EXPECT_TRUE(agree(fast.taskError, general.taskError));
  EXPECT_EQ(fast.rank, general.rank);
  EXPECT_EQ(fast.metSingularity, general.metSingularity);
  EXPECT_EQ(fast.secondaryRows, 1);
  EXPECT_EQ(fast.secondaryRank, general.secondaryRank);
}

TEST(BeyondTwoRowPath, PriorityAgreesWithItsSvdPathAndTheFormula) {
  for (const PathCase& c : pathCases()) {
    SCOPED_TRACE(c.label);
    const Eigen::MatrixXd& jc = c.extra.jacobian;
    const Eigen::VectorXd& zdot = c.extra.desiredRate;
    for (double lambda : {0.0, 0.05}) {
      TaskPriorityResult fast;
      TaskPriorityResult general;
      solveOnBothPaths<TaskPrioritySolver, TaskPriorityOptions>(c, lambda, fast, general);
      ASSERT_TRUE(fast.ok() && general.ok());
      const Eigen::VectorXd particular = referenceInverse(c.jacobian, 0.0) * c.taskRate;
      const Eigen::MatrixXd projected = jc * referenceProjector(c.jacobian);
      const Eigen::MatrixXd projectedInverse =
          referenceInverse(projected, lambda, pinvTolerance(jc, jc.norm()));
      const Eigen::VectorXd expected = particular + projectedInverse * (zdot - jc * particular);
      EXPECT_TRUE(agree(fast.jointRates, expected));
      expectSamePriorityAnswer(fast, general);
      EXPECT_EQ(fast.secondaryFullRank, general.secondaryFullRank);
    }
  }
}

TEST(BeyondTwoRowPath, SingularityRobustPriorityAgreesWithItsSvdPathAndTheFormula) {
  for (const PathCase& c : pathCases()) {
    SCOPED_TRACE(c.label);
    const Eigen::MatrixXd& jc = c.extra.jacobian;
    for (double lambda : {0.0, 0.05}) {
      SingularityRobustPriorityResult fast;
      SingularityRobustPriorityResult general;
      solveOnBothPaths<SingularityRobustPrioritySolver, SingularityRobustPriorityOptions>(
          c, lambda, fast, general);
      ASSERT_TRUE(fast.ok() && general.ok());
      const Eigen::VectorXd expected =
          referenceInverse(c.jacobian, lambda) * c.taskRate +
          referenceProjector(c.jacobian) * referenceInverse(jc, lambda) * c.extra.desiredRate;
      EXPECT_TRUE(agree(fast.jointRates, expected));
      expectSamePriorityAnswer(fast, general);
    }
  }
}

TEST(BeyondTwoRowPath, NoSecondaryRowIsThePseudoInverseOnBothPriorityMethods) {
  const TaskBlock none;
  for (const PathCase& c : pathCases()) {
    SCOPED_TRACE(c.label);
    const Eigen::VectorXd expected = referenceInverse(c.jacobian, 0.0) * c.taskRate;
    TaskPriorityResult priority;
    TaskPrioritySolver().solve(c.jacobian, c.taskRate, none, priority);
    SingularityRobustPriorityResult robust;
    SingularityRobustPrioritySolver().solve(c.jacobian, c.taskRate, none, robust);
    ASSERT_TRUE(priority.ok() && robust.ok());
    EXPECT_TRUE(agree(priority.jointRates, expected));
    EXPECT_TRUE(agree(robust.jointRates, expected));
    EXPECT_EQ(priority.secondaryRows, 0);
    EXPECT_EQ(robust.secondaryRows, 0);
  }
}

TEST(BeyondTwoRowPath, WeightedLeastNormAgreesWithItsSvdPathAndTheFormula) {
  for (const PathCase& c : pathCases()) {
    SCOPED_TRACE(c.label);
    const Eigen::Index n = c.jacobian.cols();
    std::mt19937 rng(static_cast<std::uint32_t>(n) * 101u);
    const Eigen::VectorXd weights = samples::randomVector(rng, n, 1.0, 30.0);
    WeightedLeastNormOptions options;
    WeightedLeastNormResult fast;
    WeightedLeastNormSolver(options).solve(c.jacobian, c.taskRate, weights, fast);
    options.keepMatrices = true;
    WeightedLeastNormResult general;
    WeightedLeastNormSolver(options).solve(c.jacobian, c.taskRate, weights, general);
    ASSERT_TRUE(fast.ok() && general.ok());
    const Eigen::VectorXd scale = weights.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd scaled = c.jacobian * scale.asDiagonal();
    const Eigen::VectorXd expected =
        scale.asDiagonal() * (referenceInverse(scaled, 0.0) * c.taskRate);
    EXPECT_TRUE(agree(fast.jointRates, expected));
    EXPECT_TRUE(agree(fast.jointRates, general.jointRates));
    EXPECT_TRUE(agree(fast.singularValues, general.singularValues));
    EXPECT_TRUE(agree(fast.taskError, general.taskError));
    EXPECT_EQ(fast.rank, general.rank);
  }
}

// Buss and Kim's formula of the header, from a JacobiSVD of J.
Eigen::VectorXd referenceSelectivelyDamped(const Eigen::MatrixXd& j, const Eigen::VectorXd& xdot,
                                           double gammaMax) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double tolerance = pinvTolerance(j, sigma[0]);
  const Eigen::VectorXd rho = j.colwise().norm().transpose();
  const auto clamp = [](Eigen::VectorXd w, double bound) {
    const double largest = w.cwiseAbs().maxCoeff();
    return largest <= bound ? w : Eigen::VectorXd(w * (bound / largest));
  };
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(j.cols());
  for (int i = 0; i < sigma.size(); ++i) {
    if (!(sigma[i] > tolerance))
      continue;
    const Eigen::VectorXd v = svd.matrixV().col(i);
    const double alpha = svd.matrixU().col(i).dot(xdot);
    const double ratio = v.cwiseAbs().dot(rho) / sigma[i];
    sum += clamp((alpha / sigma[i]) * v, gammaMax * std::min(1.0, 1.0 / ratio));
  }
  return clamp(sum, gammaMax);
}

TEST(BeyondTwoRowPath, SelectivelyDampedAgreesWithTheFormula) {
  int clamped = 0;
  for (const PathCase& c : pathCases()) {
    SCOPED_TRACE(c.label);
    for (double gammaMax : {kDefaultGammaMax, 0.05, 50.0}) {
      SelectivelyDampedOptions options;
      options.gammaMax = gammaMax;
      SelectivelyDampedResult fast;
      SelectivelyDampedSolver(options).solve(c.jacobian, c.taskRate, fast);
      ASSERT_TRUE(fast.ok());
      EXPECT_TRUE(
          agree(fast.jointRates, referenceSelectivelyDamped(c.jacobian, c.taskRate, gammaMax)));
      const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(c.jacobian).singularValues();
      EXPECT_TRUE(agree(fast.singularValues, sigma));
      EXPECT_LE(fast.jointRates.cwiseAbs().maxCoeff(), gammaMax * (1.0 + 1e-15));
      clamped += fast.clampedTotal ? 1 : 0;
    }
  }
  EXPECT_GT(clamped, 0);  // the sweep reaches the final clamp too
}

TEST(BeyondTwoRowPath, SaturationInNullSpaceAgreesWithItsSvdPath) {
  int slowed = 0;
  for (const PathCase& c : pathCases()) {
    SCOPED_TRACE(c.label);
    const Eigen::Index n = c.jacobian.cols();
    std::mt19937 rng(static_cast<std::uint32_t>(n) * 211u);
    for (double width : {0.6, 0.05, 1e-4}) {
      const Eigen::VectorXd upper = samples::randomVector(rng, n, 0.2 * width, width);
      const Eigen::VectorXd lower = -upper;
      SaturationInNullSpaceOptions options;
      SaturationInNullSpaceResult fast;
      SaturationInNullSpaceSolver(options).solve(c.jacobian, c.taskRate, lower, upper, fast);
      options.keepMatrices = true;
      SaturationInNullSpaceResult general;
      SaturationInNullSpaceSolver(options).solve(c.jacobian, c.taskRate, lower, upper, general);
      ASSERT_TRUE(fast.ok() && general.ok());
      EXPECT_TRUE(agree(fast.jointRates, general.jointRates));
      EXPECT_NEAR(fast.taskScale, general.taskScale, kAgreement);
      EXPECT_EQ(fast.saturatedJoints, general.saturatedJoints);
      EXPECT_EQ(fast.iterations, general.iterations);
      EXPECT_TRUE(agree(fast.singularValues, general.singularValues));
      EXPECT_TRUE(agree(fast.taskError, general.taskError));
      // The box itself is not asserted here: near rank loss the restored best answer may leave
      // it on both paths alike (saturation_in_null_space_test holds it on regular arms).
      slowed += fast.taskScale < 1.0 ? 1 : 0;
    }
  }
  EXPECT_GT(slowed, 0);
}

}  // namespace
}  // namespace redlab
