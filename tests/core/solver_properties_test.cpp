// Properties of the six velocity-level solvers of Sec. 2.2 on random arms, each solver class
// used directly and through VelocityResolver: agreement with the book's formulas evaluated
// independently here, the exactness of the exact methods, and robust failure at singular
// postures and on bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "redlab/jacobian_analysis.h"
#include "redlab/kinematics.h"
#include "redlab/solvers/augmented_jacobian.h"
#include "redlab/solvers/configuration_control.h"
#include "redlab/solvers/damped_least_squares.h"
#include "redlab/solvers/null_space_projection.h"
#include "redlab/solvers/pseudo_inverse.h"
#include "redlab/solvers/row_rank_pseudo_inverse.h"
#include "redlab/velocity_resolver.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::matricesNear;
using samples::maxAbs;
using samples::PostureSample;
using samples::randomMatrix;
using samples::randomVector;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Form = ConfigurationControlOptions::Form;

// --- Reference formulas, evaluated independently of the core --------------------------------

double scaleOf(const Eigen::MatrixXd& a) {
  return std::max(1.0, maxAbs(a));
}

Eigen::MatrixXd identity(Eigen::Index n) {
  return Eigen::MatrixXd::Identity(n, n);
}

/// (J^T J + lambda^2 I)^-1 J^T with an n x n solve (Eq. 2.47, 2.96).
Eigen::MatrixXd dampedInverse(const Eigen::MatrixXd& j, double lambda) {
  const Eigen::MatrixXd normal = j.transpose() * j + lambda * lambda * identity(j.cols());
  return normal.partialPivLu().solve(j.transpose());
}

/// Eq. 2.59 with an n x n solve; rows of W_c = 0 simply contribute nothing.
Eigen::VectorXd configurationControlRates(const Eigen::MatrixXd& je, const Eigen::VectorXd& xdot,
                                          const TaskBlock& extra, const Eigen::VectorXd& we,
                                          const Eigen::VectorXd& wv) {
  Eigen::MatrixXd normal = je.transpose() * we.asDiagonal() * je;
  Eigen::VectorXd rhs = je.transpose() * we.asDiagonal() * xdot;
  if (extra.rows() > 0) {
    normal += extra.jacobian.transpose() * extra.weights.asDiagonal() * extra.jacobian;
    rhs += extra.jacobian.transpose() * extra.weights.asDiagonal() * extra.desiredRate;
  }
  normal += Eigen::MatrixXd(wv.asDiagonal());
  return normal.partialPivLu().solve(rhs);
}

/// A block of `rows` random task rows; with `someInactive` every third row has weight zero.
TaskBlock randomTaskBlock(std::mt19937& rng, int rows, int n, bool someInactive) {
  TaskBlock block;
  block.name = "random rows";
  block.jacobian = randomMatrix(rng, rows, n);
  block.desiredRate = randomVector(rng, rows);
  block.weights = randomVector(rng, rows, 0.1, 10.0);
  if (someInactive)
    for (int i = 0; i < rows; i += 3)
      block.weights[i] = 0.0;
  return block;
}

/// Exactly r = n - m random rows, as the augmented Jacobian needs.
TaskBlock augmentingRows(std::mt19937& rng, const Eigen::MatrixXd& je) {
  return randomTaskBlock(rng, static_cast<int>(je.cols() - je.rows()), static_cast<int>(je.cols()),
                         false);
}

/// A Jacobian to solve with, and its rank.
struct JacobianCase {
  std::string label;
  Eigen::MatrixXd matrix;
  int rank{0};

  const Eigen::MatrixXd& jacobian() const { return matrix; }
};

JacobianCase fromSample(const PostureSample& sample) {
  return {sample.label + (sample.space == TaskSpace::Position ? ", position" : ", pose"),
          sample.jacobian(), sample.rank};
}

/// Full-row-rank cases: random arms in both task spaces (m = 2, 3), then random matrices with
/// m = 1, 4 and 6 rows, so that the solvers' paths for other task sizes are exercised too.
std::vector<JacobianCase> regularCases() {
  std::vector<JacobianCase> cases;
  for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation})
    for (const PostureSample& sample : samples::regularSamples(space))
      cases.push_back(fromSample(sample));
  std::mt19937 rng(900);
  for (int m : {1, 4, 6}) {
    for (int n : {m + 1, m + 5, 30}) {
      cases.push_back({"random " + std::to_string(m) + " x " + std::to_string(n) + " matrix",
                       randomMatrix(rng, m, n), m});
    }
  }
  return cases;
}

/// Rank-deficient cases: the singular arm postures, a zero row vector (rank 0) and 4 x n
/// matrices whose last two rows repeat or combine the first two (rank 2).
std::vector<JacobianCase> singularCases() {
  std::vector<JacobianCase> cases;
  for (const PostureSample& sample : samples::singularSamples())
    cases.push_back(fromSample(sample));
  std::mt19937 rng(901);
  for (int n : {2, 9, 30})
    cases.push_back({"zero 1 x " + std::to_string(n) + " matrix", Eigen::MatrixXd::Zero(1, n), 0});
  for (int n : {5, 12, 30}) {
    Eigen::MatrixXd a = randomMatrix(rng, 4, n);
    a.row(2) = a.row(0);
    a.row(3) = 2.0 * a.row(0) - a.row(1);
    cases.push_back({"rank-2 4 x " + std::to_string(n) + " matrix", a, 2});
  }
  return cases;
}

std::vector<JacobianCase> allCases() {
  std::vector<JacobianCase> cases = regularCases();
  for (const JacobianCase& c : singularCases())
    cases.push_back(c);
  return cases;
}

const std::string& describe(const JacobianCase& c) {
  return c.label;
}

/// Resolver settings for `method` with lambda = 0.05 and singular values computed.
ResolverSettings settingsFor(Method method) {
  ResolverSettings settings;
  settings.method = method;
  settings.lambda = 0.05;
  settings.nullSpaceLambda = 0.0;
  settings.computeSingularValues = true;
  return settings;
}

/// Succeeds when the solve failed with `expected` and left finite zeros of the right sizes.
::testing::AssertionResult failedWithZeros(const VelocitySolution& result, SolveStatus expected,
                                           Eigen::Index n, Eigen::Index m) {
  if (result.status != expected)
    return ::testing::AssertionFailure() << "status is '" << toString(result.status)
                                         << "', expected '" << toString(expected) << "'";
  if (result.jointRates.size() != n || result.taskError.size() != m)
    return ::testing::AssertionFailure() << "rates have " << result.jointRates.size()
                                         << " entries, task error " << result.taskError.size();
  if (!samples::allZero(result.jointRates) || !samples::allZero(result.taskError))
    return ::testing::AssertionFailure() << "rates or task error are not finite zeros";
  if (result.message.empty())
    return ::testing::AssertionFailure() << "no message";
  return ::testing::AssertionSuccess();
}

// --- Pseudo-inverse (Eq. 2.15-2.17) ---------------------------------------------------------

TEST(PseudoInverseSolver, RatesArePseudoInverseTimesTaskRateAtAnyRank) {
  std::mt19937 rng(1);
  const std::vector<JacobianCase> all = allCases();
  PseudoInverseSolver solver;
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const JacobianAnalysis analysis = analyzeJacobian(j);
    const Eigen::VectorXd expected = pseudoInverseFromAnalysis(analysis) * xdot;
    const PseudoInverseResult result = solver.solve(j, xdot);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-10 * scaleOf(expected)));
    EXPECT_EQ(result.rank, sample.rank);
    EXPECT_EQ(result.metSingularity, sample.rank < j.rows());
    EXPECT_TRUE(matricesNear(result.singularValues, analysis.singularValues, 1e-12));
    EXPECT_TRUE(matricesNear(result.taskError, j * result.jointRates - xdot, 1e-12));
  }
}

TEST(PseudoInverseSolver, MeetsTheTaskExactlyAtFullRank) {
  std::mt19937 rng(2);
  PseudoInverseSolver solver;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const PseudoInverseResult result = solver.solve(j, xdot);
    EXPECT_TRUE(matricesNear(j * result.jointRates, xdot, 1e-10));
    EXPECT_LE(maxAbs(result.taskError), 1e-10);
  }
}

TEST(PseudoInverseSolver, AtASingularityGivesTheMinimumNormLeastSquaresRate) {
  std::mt19937 rng(3);
  PseudoInverseSolver solver;
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const JacobianAnalysis analysis = analyzeJacobian(j);
    const PseudoInverseResult result = solver.solve(j, xdot);
    // J q-dot is the projection of x-dot onto R(J), and q-dot has no null-space part.
    const Eigen::MatrixXd& range = analysis.rangeBasis;
    EXPECT_TRUE(matricesNear(j * result.jointRates, range * (range.transpose() * xdot), 1e-10));
    EXPECT_LE(maxAbs(analysis.nullSpaceBasis.transpose() * result.jointRates),
              1e-10 * scaleOf(result.jointRates));
  }
}

TEST(PseudoInverseSolver, KeptMatricesAreTheSvdFactorsAndThePseudoInverse) {
  PseudoInverseOptions options;
  options.keepMatrices = true;
  PseudoInverseSolver solver(options);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const PseudoInverseResult result = solver.solve(j, Eigen::VectorXd::Ones(j.rows()));
    const Eigen::MatrixXd expected = pseudoInverseFromAnalysis(analyzeJacobian(j));
    EXPECT_TRUE(matricesNear(result.pseudoInverse, expected, 1e-10 * scaleOf(expected)));
    ASSERT_EQ(result.u.rows(), j.rows());
    ASSERT_EQ(result.u.cols(), j.rows());
    ASSERT_EQ(result.v.rows(), j.cols());
    ASSERT_EQ(result.v.cols(), j.cols());
    EXPECT_TRUE(matricesNear(result.v.transpose() * result.v, identity(j.cols()), 1e-12));
  }
}

TEST(PseudoInverseSolver, AGivenRankToleranceDropsTheDirectionsBelowIt) {
  std::mt19937 rng(33);
  for (const PostureSample& sample : samples::regularSamples(TaskSpace::PositionOrientation)) {
    SCOPED_TRACE(sample.label);
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd sigma = analyzeJacobian(j).singularValues;
    PseudoInverseOptions options;
    options.rankTolerance = std::sqrt(sigma[1] * sigma[2]);  // between sigma_2 and sigma_3
    const Eigen::VectorXd xdot = randomVector(rng, 3);
    const PseudoInverseResult result = PseudoInverseSolver(options).solve(j, xdot);
    const Eigen::VectorXd expected =
        pseudoInverseFromAnalysis(analyzeJacobian(j, options.rankTolerance)) * xdot;
    EXPECT_EQ(result.rank, 2);
    EXPECT_TRUE(result.metSingularity);
    EXPECT_EQ(result.tolerance, options.rankTolerance);
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-10 * scaleOf(expected)));
  }
}

// --- Full-row-rank pseudo-inverse (Eq. 2.18) ------------------------------------------------

TEST(RowRankPseudoInverseSolver, EqualsThePseudoInverseAtFullRank) {
  std::mt19937 rng(4);
  RowRankOptions options;
  options.keepMatrices = true;
  RowRankPseudoInverseSolver solver(options);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const Eigen::MatrixXd pinv = pseudoInverseFromAnalysis(analyzeJacobian(j));
    const RowRankResult result = solver.solve(j, xdot);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, pinv * xdot, 1e-9 * scaleOf(pinv * xdot)));
    EXPECT_TRUE(matricesNear(result.pseudoInverse, pinv, 1e-9 * scaleOf(pinv)));
    EXPECT_GT(result.reciprocalCondition, 0.0);
  }
}

TEST(RowRankPseudoInverseSolver, ReportsSingularMatrixWithZeroRatesAtRankDeficiency) {
  std::mt19937 rng(5);
  RowRankOptions options;
  options.computeSingularValues = true;
  RowRankPseudoInverseSolver solver(options);
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const RowRankResult result = solver.solve(j, randomVector(rng, static_cast<int>(j.rows())));
    EXPECT_TRUE(failedWithZeros(result, SolveStatus::SingularMatrix, j.cols(), j.rows()));
    EXPECT_TRUE(result.metSingularity);
    EXPECT_EQ(result.rank, sample.rank);
  }
}

// --- Null-space projection (Eq. 2.19-2.21, 2.94-2.97) ---------------------------------------

TEST(NullSpaceProjectionSolver, ExactHomogeneousRateDoesNotMoveTheEndEffector) {
  std::mt19937 rng(6);
  const std::vector<JacobianCase> all = allCases();
  NullSpaceProjectionSolver solver;
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const int n = static_cast<int>(j.cols());
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const Eigen::VectorXd v = randomVector(rng, n, -3.0, 3.0);
    const NullSpaceProjectionResult result = solver.solve(j, xdot, v);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LE(maxAbs(j * result.homogeneousRate), 1e-10 * scaleOf(j) * scaleOf(v));
    const Eigen::MatrixXd pinv = pseudoInverseFromAnalysis(analyzeJacobian(j));
    EXPECT_TRUE(matricesNear(result.particularRate, pinv * xdot, 1e-10 * scaleOf(pinv * xdot)));
    EXPECT_TRUE(
        matricesNear(result.homogeneousRate, (identity(n) - pinv * j) * v, 1e-10 * scaleOf(v)));
    EXPECT_TRUE(
        matricesNear(result.jointRates, result.particularRate + result.homogeneousRate, 1e-14));
  }
}

TEST(NullSpaceProjectionSolver, ExactProjectorIsASymmetricIdempotentAnnihilatorOfJ) {
  NullSpaceProjectionOptions options;
  options.keepMatrices = true;
  NullSpaceProjectionSolver solver(options);
  const std::vector<JacobianCase> all = allCases();
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::Index n = j.cols();
    const NullSpaceProjectionResult result =
        solver.solve(j, Eigen::VectorXd::Zero(j.rows()), Eigen::VectorXd::Ones(n));
    const Eigen::MatrixXd& projector = result.projector;
    ASSERT_EQ(projector.rows(), n);
    ASSERT_EQ(projector.cols(), n);
    EXPECT_LE(maxAbs(j * projector), 1e-10 * scaleOf(j)) << "J N = 0";
    EXPECT_TRUE(matricesNear(projector * projector, projector, 1e-10)) << "N^2 = N";
    EXPECT_TRUE(matricesNear(projector.transpose(), projector, 1e-10)) << "N^T = N";
    // Its trace is the null-space dimension n - rank.
    EXPECT_NEAR(projector.trace(), static_cast<double>(n - sample.rank), 1e-9);
  }
}

TEST(NullSpaceProjectionSolver, DampedVariantIsEq2_97) {
  std::mt19937 rng(7);
  const std::vector<JacobianCase> all = allCases();
  for (double lambda : {0.01, 0.1, 0.5}) {
    NullSpaceProjectionOptions options;
    options.lambda = lambda;
    options.keepMatrices = true;
    NullSpaceProjectionSolver solver(options);
    for (const JacobianCase& sample : all) {
      SCOPED_TRACE(describe(sample) + ", lambda " + std::to_string(lambda));
      const Eigen::MatrixXd j = sample.jacobian();
      const Eigen::Index n = j.cols();
      const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
      const Eigen::VectorXd v = randomVector(rng, static_cast<int>(n));
      const Eigen::MatrixXd inverse = dampedInverse(j, lambda);
      const Eigen::VectorXd expected = inverse * xdot + (identity(n) - inverse * j) * v;
      const NullSpaceProjectionResult result = solver.solve(j, xdot, v);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-9 * scaleOf(expected)));
      EXPECT_TRUE(matricesNear(result.particularRate, inverse * xdot, 1e-9 * scaleOf(expected)));
      EXPECT_TRUE(matricesNear(result.pseudoInverse, inverse, 1e-9 * scaleOf(inverse)));
      EXPECT_TRUE(matricesNear(result.projector, identity(n) - inverse * j, 1e-9));
    }
  }
}

TEST(NullSpaceProjectionSolver, ZeroSecondaryVectorGivesThePseudoInverseSolution) {
  std::mt19937 rng(8);
  NullSpaceProjectionSolver solver;
  PseudoInverseSolver pinv;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const NullSpaceProjectionResult result = solver.solve(j, xdot, Eigen::VectorXd::Zero(j.cols()));
    EXPECT_TRUE(samples::allZero(result.homogeneousRate));
    const Eigen::VectorXd expected = pinv.solve(j, xdot).jointRates;
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-12 * scaleOf(expected)));
  }
}

TEST(NullSpaceProjectionSolver, RejectsANegativeOrNonFiniteLambda) {
  NullSpaceProjectionOptions options;
  options.lambda = -0.1;
  EXPECT_THROW(NullSpaceProjectionSolver{options}, std::invalid_argument);
  NullSpaceProjectionSolver solver;
  EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  options.lambda = kNaN;
  EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  EXPECT_EQ(solver.options().lambda, 0.0);
}

TEST(NullSpaceProjectionSolver, SecondaryVectorOfTheWrongSizeThrows) {
  NullSpaceProjectionSolver solver;
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(2, 4);
  EXPECT_THROW(solver.solve(j, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

TEST(NullSpaceProjectionSolver, NonFiniteSecondaryVectorIsInvalidInput) {
  NullSpaceProjectionSolver solver;
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(2, 4);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(4);
  v[2] = kNaN;
  EXPECT_TRUE(failedWithZeros(solver.solve(j, Eigen::VectorXd::Ones(2), v),
                              SolveStatus::InvalidInput, 4, 2));
}

// --- Damped least squares (Eq. 2.43-2.48) ---------------------------------------------------

TEST(DampedLeastSquaresSolver, IsEq2_47EvaluatedWithAnNByNSolve) {
  std::mt19937 rng(9);
  const std::vector<JacobianCase> all = allCases();
  for (double lambda : {0.01, 0.1, 1.0}) {
    DampedLeastSquaresOptions options;
    options.lambda = lambda;
    options.keepMatrices = true;
    DampedLeastSquaresSolver solver(options);
    for (const JacobianCase& sample : all) {
      SCOPED_TRACE(describe(sample) + ", lambda " + std::to_string(lambda));
      const Eigen::MatrixXd j = sample.jacobian();
      const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
      const Eigen::MatrixXd inverse = dampedInverse(j, lambda);
      const DampedLeastSquaresResult result = solver.solve(j, xdot);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(matricesNear(result.jointRates, inverse * xdot, 1e-9 * scaleOf(inverse * xdot)));
      EXPECT_TRUE(matricesNear(result.dampedInverse, inverse, 1e-9 * scaleOf(inverse)));
      EXPECT_TRUE(matricesNear(result.taskError, j * result.jointRates - xdot, 1e-12));
    }
  }
}

TEST(DampedLeastSquaresSolver, TendsToThePseudoInverseAsLambdaVanishes) {
  std::mt19937 rng(10);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const Eigen::VectorXd exact = pseudoInverseFromAnalysis(analyzeJacobian(j)) * xdot;
    double previousError = std::numeric_limits<double>::infinity();
    for (double lambda : {1e-2, 1e-4, 1e-6}) {
      DampedLeastSquaresOptions options;
      options.lambda = lambda;
      const Eigen::VectorXd rates = DampedLeastSquaresSolver(options).solve(j, xdot).jointRates;
      const double error = maxAbs(rates - exact) / scaleOf(exact);
      EXPECT_LT(error, previousError) << "lambda " << lambda;
      previousError = error;
    }
    EXPECT_LT(previousError, 1e-6);
  }
}

TEST(DampedLeastSquaresSolver, RatesAreBoundedByTaskRateOverTwoLambda) {
  std::mt19937 rng(11);
  const std::vector<JacobianCase> all = allCases();
  for (double lambda : {1e-3, 0.05, 0.5}) {
    DampedLeastSquaresOptions options;
    options.lambda = lambda;
    DampedLeastSquaresSolver solver(options);
    for (const JacobianCase& sample : all) {
      SCOPED_TRACE(describe(sample));
      const Eigen::MatrixXd j = sample.jacobian();
      const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()), -5.0, 5.0);
      const DampedLeastSquaresResult result = solver.solve(j, xdot);
      ASSERT_TRUE(result.ok()) << result.message;
      ASSERT_TRUE(result.jointRates.allFinite());
      EXPECT_LE(result.jointRates.norm(), xdot.norm() * dampedGainBound(lambda) * (1.0 + 1e-12));
    }
  }
}

TEST(DampedLeastSquaresSolver, WithoutDampingIsThePseudoInverseOrReportsSingularMatrix) {
  std::mt19937 rng(12);
  DampedLeastSquaresOptions options;
  options.lambda = 0.0;
  DampedLeastSquaresSolver solver(options);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
    const Eigen::VectorXd exact = pseudoInverseFromAnalysis(analyzeJacobian(j)) * xdot;
    const DampedLeastSquaresResult result = solver.solve(j, xdot);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, exact, 1e-9 * scaleOf(exact)));
  }
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const DampedLeastSquaresResult result =
        solver.solve(j, randomVector(rng, static_cast<int>(j.rows())));
    EXPECT_TRUE(failedWithZeros(result, SolveStatus::SingularMatrix, j.cols(), j.rows()));
    EXPECT_TRUE(result.metSingularity);
  }
}

TEST(DampedLeastSquaresSolver, ReportsTheRankWhenAskedForSingularValues) {
  DampedLeastSquaresOptions options;
  options.computeSingularValues = true;
  DampedLeastSquaresSolver solver(options);
  const std::vector<JacobianCase> all = allCases();
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd j = sample.jacobian();
    const DampedLeastSquaresResult result = solver.solve(j, Eigen::VectorXd::Ones(j.rows()));
    EXPECT_EQ(result.rank, sample.rank);
    EXPECT_EQ(result.metSingularity, sample.rank < j.rows());
    EXPECT_EQ(result.singularValues.size(), j.rows());
  }
}

TEST(DampedLeastSquaresSolver, RejectsANegativeOrNonFiniteLambda) {
  DampedLeastSquaresOptions options;
  options.lambda = -1e-3;
  EXPECT_THROW(DampedLeastSquaresSolver{options}, std::invalid_argument);
  DampedLeastSquaresSolver solver;
  EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  options.lambda = std::numeric_limits<double>::infinity();
  EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  EXPECT_EQ(solver.options().lambda, DampedLeastSquaresOptions{}.lambda);
}

// --- Augmented Jacobian (Eq. 2.33-2.36) -----------------------------------------------------

TEST(AugmentedJacobianSolver, IsTheInverseOfTheAugmentedJacobianAndMeetsBothTasks) {
  std::mt19937 rng(13);
  AugmentedJacobianOptions options;
  options.keepMatrices = true;
  AugmentedJacobianSolver solver(options);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(je.rows()));
    const TaskBlock extra = augmentingRows(rng, je);
    Eigen::MatrixXd ja(je.cols(), je.cols());
    ja << je, extra.jacobian;
    Eigen::VectorXd ydot(je.cols());
    ydot << xdot, extra.desiredRate;
    const Eigen::VectorXd expected = ja.fullPivLu().solve(ydot);
    const AugmentedJacobianResult result = solver.solve(je, xdot, extra);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-9 * scaleOf(expected)));
    EXPECT_TRUE(matricesNear(je * result.jointRates, xdot, 1e-9)) << "J_e q-dot = x-dot";
    EXPECT_TRUE(matricesNear(extra.jacobian * result.jointRates, extra.desiredRate, 1e-9))
        << "J_c q-dot = z-dot";
    EXPECT_LE(maxAbs(result.taskError), 1e-9);
    EXPECT_LE(maxAbs(result.extraError), 1e-9);
    EXPECT_NEAR(result.determinant, ja.determinant(), 1e-9 * std::abs(ja.determinant()));
    EXPECT_TRUE(matricesNear(result.augmentedJacobian, ja, 0.0));
    EXPECT_TRUE(matricesNear(result.inverse * ja, identity(ja.rows()), 1e-9));
  }
}

TEST(AugmentedJacobianSolver, IgnoresTheWeightsOfTheBlock) {
  std::mt19937 rng(14);
  AugmentedJacobianSolver solver;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(je.rows()));
    TaskBlock extra = augmentingRows(rng, je);
    const Eigen::VectorXd weighted = solver.solve(je, xdot, extra).jointRates;
    extra.weights.setZero();
    EXPECT_TRUE(matricesNear(solver.solve(je, xdot, extra).jointRates, weighted, 0.0));
  }
}

TEST(AugmentedJacobianSolver, ReportsAnAlgorithmicSingularityWhenJcRepeatsJe) {
  std::mt19937 rng(15);
  AugmentedJacobianSolver solver;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(je.rows()));
    if (je.cols() == je.rows())
      continue;  // r = 0: there is no row to make dependent.
    TaskBlock extra = augmentingRows(rng, je);
    // The first row of J_e itself, then (with m >= 2) a combination of its rows.
    std::vector<Eigen::RowVectorXd> dependentRows = {je.row(0)};
    if (je.rows() >= 2)
      dependentRows.push_back(0.3 * je.row(0) - 1.7 * je.row(1));
    for (const Eigen::RowVectorXd& dependent : dependentRows) {
      extra.jacobian.row(0) = dependent;
      const AugmentedJacobianResult result = solver.solve(je, xdot, extra);
      EXPECT_TRUE(
          failedWithZeros(result, SolveStatus::AlgorithmicSingularity, je.cols(), je.rows()));
      EXPECT_FALSE(result.metSingularity);
      EXPECT_TRUE(samples::allZero(result.extraError));
      EXPECT_EQ(result.extraError.size(), extra.rows());
    }
  }
}

TEST(AugmentedJacobianSolver, ReportsAKinematicSingularityWhenJeLosesRank) {
  std::mt19937 rng(16);
  AugmentedJacobianSolver solver;
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const TaskBlock extra = augmentingRows(rng, je);
    const AugmentedJacobianResult result =
        solver.solve(je, randomVector(rng, static_cast<int>(je.rows())), extra);
    EXPECT_TRUE(failedWithZeros(result, SolveStatus::KinematicSingularity, je.cols(), je.rows()));
    EXPECT_TRUE(result.metSingularity);
  }
}

TEST(AugmentedJacobianSolver, WrongNumberOfExtraRowsIsInvalidInput) {
  std::mt19937 rng(17);
  AugmentedJacobianSolver solver;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int r = n - static_cast<int>(je.rows());
    for (int rows : {r - 1, r + 1, r + 4}) {
      if (rows < 0)
        continue;
      const TaskBlock extra = randomTaskBlock(rng, rows, n, false);
      const AugmentedJacobianResult result =
          solver.solve(je, Eigen::VectorXd::Ones(je.rows()), extra);
      EXPECT_TRUE(failedWithZeros(result, SolveStatus::InvalidInput, n, je.rows())) << rows;
    }
  }
}

TEST(AugmentedJacobianSolver, ASquareJacobianNeedsNoExtraRows) {
  // r = n - m = 0: an empty block, as TaskBlock{} or VelocityResolver's default gives, turns
  // the method into q-dot = J_e^-1 x-dot.
  std::mt19937 rng(32);
  std::vector<Eigen::MatrixXd> squares = {
      samples::regularSamples(TaskSpace::PositionOrientation).front().jacobian()};
  for (int n : {1, 4, 7})
    squares.push_back(randomMatrix(rng, n, n) + 3.0 * identity(n));
  AugmentedJacobianSolver solver;
  VelocityResolver resolver(settingsFor(Method::Augmented));
  for (const Eigen::MatrixXd& je : squares) {
    SCOPED_TRACE(std::to_string(je.rows()) + " x " + std::to_string(je.cols()));
    ASSERT_EQ(je.rows(), je.cols());
    const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(je.rows()));
    const Eigen::VectorXd expected = je.fullPivLu().solve(xdot);
    const AugmentedJacobianResult result = solver.solve(je, xdot, TaskBlock{});
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-10 * scaleOf(expected)));
    EXPECT_EQ(result.extraError.size(), 0);
    EXPECT_TRUE(
        matricesNear(resolver.resolve(je, xdot).jointRates, expected, 1e-10 * scaleOf(expected)));
  }
}

TEST(AugmentedJacobianSolver, NonFiniteDesiredRateIsInvalidInput) {
  std::mt19937 rng(18);
  const JacobianCase sample = regularCases().front();
  const Eigen::MatrixXd je = sample.jacobian();
  TaskBlock extra = augmentingRows(rng, je);
  extra.desiredRate[0] = kNaN;
  AugmentedJacobianSolver solver;
  EXPECT_TRUE(failedWithZeros(solver.solve(je, Eigen::VectorXd::Ones(je.rows()), extra),
                              SolveStatus::InvalidInput, je.cols(), je.rows()));
}

// --- Configuration control (Eq. 2.55-2.59) --------------------------------------------------

/// Numbers of additional task rows to try for an n-joint arm with an m-row main task.
std::vector<int> taskRowCounts(int n, int m) {
  std::vector<int> counts = {0, 1, 2, n - m, n, n + 3};
  if (n - m - 1 > 2)
    counts.push_back(n - m - 1);
  return counts;
}

ConfigurationControlOptions randomWeights(std::mt19937& rng, Eigen::Index m, Eigen::Index n) {
  ConfigurationControlOptions options;
  options.mainWeights = randomVector(rng, static_cast<int>(m), 0.5, 5.0);
  options.dampingWeights = randomVector(rng, static_cast<int>(n), 0.01, 1.0);
  return options;
}

TEST(ConfigurationControlSolver, IsEq2_59EvaluatedWithAnNByNSolve) {
  std::mt19937 rng(19);
  const std::vector<JacobianCase> all = allCases();
  for (const JacobianCase& sample : all) {
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    for (int rows : taskRowCounts(n, m)) {
      SCOPED_TRACE(describe(sample) + ", " + std::to_string(rows) + " task rows");
      ConfigurationControlOptions options = randomWeights(rng, m, n);
      options.keepMatrices = true;
      ConfigurationControlSolver solver(options);
      const Eigen::VectorXd xdot = randomVector(rng, m);
      const TaskBlock extra = randomTaskBlock(rng, rows, n, true);
      const Eigen::VectorXd expected =
          configurationControlRates(je, xdot, extra, options.mainWeights, options.dampingWeights);
      const ConfigurationControlResult result = solver.solve(je, xdot, extra);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-9 * scaleOf(expected)));
      EXPECT_EQ(result.activeTaskRows, extra.activeRows());
      EXPECT_TRUE(matricesNear(result.taskError, je * result.jointRates - xdot, 1e-12));
      ASSERT_EQ(result.extraError.size(), rows);
      if (rows > 0) {
        EXPECT_TRUE(matricesNear(result.extraError,
                                 extra.jacobian * result.jointRates - extra.desiredRate, 1e-12));
      }
      EXPECT_TRUE(matricesNear(result.normalMatrix * result.normalInverse, identity(n), 1e-8));
    }
  }
}

TEST(ConfigurationControlSolver, JointSpaceAndTaskSpaceFormsAgree) {
  std::mt19937 rng(20);
  const std::vector<JacobianCase> all = allCases();
  for (const JacobianCase& sample : all) {
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    for (int rows : taskRowCounts(n, m)) {
      SCOPED_TRACE(describe(sample) + ", " + std::to_string(rows) + " task rows");
      ConfigurationControlOptions options = randomWeights(rng, m, n);
      const Eigen::VectorXd xdot = randomVector(rng, m);
      const TaskBlock extra = randomTaskBlock(rng, rows, n, true);
      options.form = Form::JointSpace;
      const ConfigurationControlResult joint =
          ConfigurationControlSolver(options).solve(je, xdot, extra);
      options.form = Form::TaskSpace;
      const ConfigurationControlResult task =
          ConfigurationControlSolver(options).solve(je, xdot, extra);
      ASSERT_TRUE(joint.ok()) << joint.message;
      ASSERT_TRUE(task.ok()) << task.message;
      EXPECT_FALSE(joint.usedTaskSpaceForm);
      EXPECT_TRUE(task.usedTaskSpaceForm);
      EXPECT_TRUE(
          matricesNear(task.jointRates, joint.jointRates, 1e-10 * scaleOf(joint.jointRates)));
      // Automatic picks the task-space form exactly when it is the smaller system.
      options.form = Form::Automatic;
      const ConfigurationControlResult automatic =
          ConfigurationControlSolver(options).solve(je, xdot, extra);
      EXPECT_EQ(automatic.usedTaskSpaceForm, m + extra.activeRows() < n);
    }
  }
}

TEST(ConfigurationControlSolver, InactiveRowsChangeNothing) {
  std::mt19937 rng(21);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    ConfigurationControlSolver solver(randomWeights(rng, m, n));
    const Eigen::VectorXd xdot = randomVector(rng, m);
    TaskBlock extra = randomTaskBlock(rng, 4, n, false);
    extra.weights[1] = 0.0;
    extra.weights[3] = 0.0;
    TaskBlock activeOnly;
    activeOnly.jacobian.resize(2, n);
    activeOnly.jacobian << extra.jacobian.row(0), extra.jacobian.row(2);
    activeOnly.desiredRate = Eigen::Vector2d(extra.desiredRate[0], extra.desiredRate[2]);
    activeOnly.weights = Eigen::Vector2d(extra.weights[0], extra.weights[2]);
    const ConfigurationControlResult withInactive = solver.solve(je, xdot, extra);
    EXPECT_EQ(withInactive.activeTaskRows, 2);
    EXPECT_TRUE(matricesNear(withInactive.jointRates, solver.solve(je, xdot, activeOnly).jointRates,
                             1e-12 * scaleOf(withInactive.jointRates)));
  }
}

TEST(ConfigurationControlSolver, WithoutExtraRowsIsWeightedDampedLeastSquares) {
  std::mt19937 rng(22);
  const std::vector<JacobianCase> all = allCases();
  for (const JacobianCase& sample : all) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    const Eigen::VectorXd xdot = randomVector(rng, m);
    // Weighted: (J^T W_e J + W_v)^-1 J^T W_e x-dot.
    const ConfigurationControlOptions options = randomWeights(rng, m, n);
    const Eigen::MatrixXd normal = je.transpose() * options.mainWeights.asDiagonal() * je +
                                   Eigen::MatrixXd(options.dampingWeights.asDiagonal());
    const Eigen::VectorXd weighted =
        normal.partialPivLu().solve(je.transpose() * options.mainWeights.asDiagonal() * xdot);
    EXPECT_TRUE(matricesNear(ConfigurationControlSolver(options).solve(je, xdot, {}).jointRates,
                             weighted, 1e-9 * scaleOf(weighted)));
    // W_e = I and W_v = lambda^2 I: the damped least-squares solver's answer.
    const double lambda = 0.2;
    ConfigurationControlOptions plain;
    plain.mainWeights = Eigen::VectorXd::Ones(m);
    plain.dampingWeights = Eigen::VectorXd::Constant(n, lambda * lambda);
    DampedLeastSquaresOptions dlsOptions;
    dlsOptions.lambda = lambda;
    const Eigen::VectorXd dls = DampedLeastSquaresSolver(dlsOptions).solve(je, xdot).jointRates;
    EXPECT_TRUE(matricesNear(ConfigurationControlSolver(plain).solve(je, xdot, {}).jointRates, dls,
                             1e-10 * scaleOf(dls)));
    // The same through the resolver, whose default additional task is the empty block.
    ResolverSettings settings = settingsFor(Method::ConfigurationControl);
    settings.mainWeights = options.mainWeights;
    settings.dampingWeights = options.dampingWeights;
    const Resolution resolved = VelocityResolver(settings).resolve(je, xdot);
    ASSERT_TRUE(resolved.ok()) << resolved.message;
    EXPECT_TRUE(matricesNear(resolved.jointRates, weighted, 1e-9 * scaleOf(weighted)));
    EXPECT_EQ(resolved.extraError.size(), 0);
  }
}

TEST(ConfigurationControlSolver, DefaultWeightsAreUnitMainAndTenthDamping) {
  std::mt19937 rng(23);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    const Eigen::VectorXd xdot = randomVector(rng, m);
    const TaskBlock extra = randomTaskBlock(rng, 2, n, false);
    const Eigen::VectorXd expected = configurationControlRates(
        je, xdot, extra, Eigen::VectorXd::Ones(m), Eigen::VectorXd::Constant(n, 0.1));
    EXPECT_TRUE(matricesNear(ConfigurationControlSolver().solve(je, xdot, extra).jointRates,
                             expected, 1e-9 * scaleOf(expected)));
  }
}

TEST(ConfigurationControlSolver, ZeroDampingAtASingularPostureIsSingularMatrix) {
  std::mt19937 rng(24);
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    for (Form form : {Form::Automatic, Form::JointSpace, Form::TaskSpace}) {
      ConfigurationControlOptions options;
      options.dampingWeights = Eigen::VectorXd::Zero(n);
      options.form = form;
      const ConfigurationControlResult result =
          ConfigurationControlSolver(options).solve(je, randomVector(rng, m), {});
      EXPECT_TRUE(failedWithZeros(result, SolveStatus::SingularMatrix, n, m));
    }
  }
}

TEST(ConfigurationControlSolver, ZeroDampingWithAFullRankStackSolvesEq2_59) {
  // J_c = I with positive weights makes the matrix positive definite without W_v (Eq. 2.76).
  std::mt19937 rng(25);
  for (const JacobianCase& sample : singularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd je = sample.jacobian();
    const int n = static_cast<int>(je.cols());
    const int m = static_cast<int>(je.rows());
    ConfigurationControlOptions options;
    options.dampingWeights = Eigen::VectorXd::Zero(n);
    options.form = Form::TaskSpace;  // needs W_v > 0, so the joint-space form must be used
    TaskBlock extra;
    extra.jacobian = identity(n);
    extra.desiredRate = randomVector(rng, n);
    extra.weights = randomVector(rng, n, 0.5, 2.0);
    const Eigen::VectorXd xdot = randomVector(rng, m);
    const ConfigurationControlResult result =
        ConfigurationControlSolver(options).solve(je, xdot, extra);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_FALSE(result.usedTaskSpaceForm);
    const Eigen::VectorXd expected = configurationControlRates(
        je, xdot, extra, Eigen::VectorXd::Ones(m), options.dampingWeights);
    EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-9 * scaleOf(expected)));
  }
}

TEST(ConfigurationControlSolver, RejectsNegativeOrNonFiniteWeights) {
  const auto withMain = [](Eigen::VectorXd w) {
    ConfigurationControlOptions options;
    options.mainWeights = std::move(w);
    return options;
  };
  const auto withDamping = [](Eigen::VectorXd w) {
    ConfigurationControlOptions options;
    options.dampingWeights = std::move(w);
    return options;
  };
  const std::vector<ConfigurationControlOptions> bad = {
      withMain(Eigen::Vector2d(1.0, -1.0)), withMain(Eigen::Vector2d(0.0, 1.0)),
      withMain(Eigen::Vector2d(kNaN, 1.0)), withDamping(Eigen::Vector3d(0.1, -0.1, 0.1)),
      withDamping(Eigen::Vector3d(0.1, std::numeric_limits<double>::infinity(), 0.1))};
  ConfigurationControlSolver solver;
  for (const ConfigurationControlOptions& options : bad) {
    EXPECT_THROW(ConfigurationControlSolver{options}, std::invalid_argument);
    EXPECT_THROW(solver.setOptions(options), std::invalid_argument);
  }
  EXPECT_EQ(solver.options().mainWeights.size(), 0);
  EXPECT_EQ(solver.options().dampingWeights.size(), 0);
  EXPECT_NO_THROW(solver.setOptions(withDamping(Eigen::Vector3d::Zero())));
}

TEST(ConfigurationControlSolver, NegativeTaskWeightOrMisSizedWeightsThrow) {
  const Eigen::MatrixXd je = Eigen::MatrixXd::Identity(2, 4);
  const Eigen::VectorXd xdot = Eigen::VectorXd::Ones(2);
  TaskBlock extra;
  extra.jacobian = Eigen::MatrixXd::Ones(1, 4);
  extra.desiredRate = Eigen::VectorXd::Zero(1);
  extra.weights = Eigen::VectorXd::Constant(1, -1.0);
  EXPECT_THROW(ConfigurationControlSolver().solve(je, xdot, extra), std::invalid_argument);
  ConfigurationControlOptions options;
  options.mainWeights = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(ConfigurationControlSolver(options).solve(je, xdot, {}), std::invalid_argument);
  options = {};
  options.dampingWeights = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(ConfigurationControlSolver(options).solve(je, xdot, {}), std::invalid_argument);
}

// --- Every method, directly and through VelocityResolver ------------------------------------

/// What one solve needs; `extra` and `secondary` are used by the methods that take them.
struct Inputs {
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
  TaskBlock extra;
  Eigen::VectorXd secondary;
};

/// Random inputs for `method`: r = n - m rows for the augmented Jacobian, a few weighted rows
/// (one inactive) for configuration control, a random v for the null-space method.
Inputs randomInputs(std::mt19937& rng, Method method, const Eigen::MatrixXd& jacobian) {
  Inputs in;
  in.jacobian = jacobian;
  const int n = static_cast<int>(jacobian.cols());
  in.taskRate = randomVector(rng, static_cast<int>(jacobian.rows()));
  if (method == Method::Augmented)
    in.extra = augmentingRows(rng, jacobian);
  if (method == Method::ConfigurationControl)
    in.extra = randomTaskBlock(rng, 3, n, true);
  if (method == Method::NullSpace)
    in.secondary = randomVector(rng, n);
  return in;
}

/// Solves with the class of settings.method directly, configured as the resolver documents.
VelocitySolution solveDirectly(const ResolverSettings& settings, const Inputs& in) {
  switch (settings.method) {
    case Method::PseudoInverse: {
      PseudoInverseOptions options;
      options.rankTolerance = settings.rankTolerance;
      return PseudoInverseSolver(options).solve(in.jacobian, in.taskRate);
    }
    case Method::RowRank: {
      RowRankOptions options;
      options.computeSingularValues = settings.computeSingularValues;
      return RowRankPseudoInverseSolver(options).solve(in.jacobian, in.taskRate);
    }
    case Method::NullSpace: {
      NullSpaceProjectionOptions options;
      options.lambda = settings.nullSpaceLambda;
      options.rankTolerance = settings.rankTolerance;
      const Eigen::VectorXd v =
          in.secondary.size() ? in.secondary : Eigen::VectorXd::Zero(in.jacobian.cols());
      return NullSpaceProjectionSolver(options).solve(in.jacobian, in.taskRate, v);
    }
    case Method::Augmented: {
      AugmentedJacobianOptions options;
      options.computeSingularValues = settings.computeSingularValues;
      return AugmentedJacobianSolver(options).solve(in.jacobian, in.taskRate, in.extra);
    }
    case Method::DampedLeastSquares: {
      DampedLeastSquaresOptions options;
      options.lambda = settings.lambda;
      options.computeSingularValues = settings.computeSingularValues;
      return DampedLeastSquaresSolver(options).solve(in.jacobian, in.taskRate);
    }
    case Method::ConfigurationControl: {
      ConfigurationControlOptions options;
      options.mainWeights = settings.mainWeights;
      options.dampingWeights = settings.dampingWeights;
      options.computeSingularValues = settings.computeSingularValues;
      return ConfigurationControlSolver(options).solve(in.jacobian, in.taskRate, in.extra);
    }
  }
  throw std::logic_error("unknown method");
}

Resolution solveWithResolver(const ResolverSettings& settings, const Inputs& in) {
  VelocityResolver resolver(settings);
  return resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary);
}

/// Runs `check` on the direct result and on the resolver's, labelled by method and path.
void forBothPaths(const ResolverSettings& settings, const Inputs& in,
                  const std::function<void(const VelocitySolution&)>& check) {
  {
    SCOPED_TRACE(std::string(methodInfo(settings.method).key) + " solver class");
    check(solveDirectly(settings, in));
  }
  {
    SCOPED_TRACE(std::string(methodInfo(settings.method).key) + " through VelocityResolver");
    check(solveWithResolver(settings, in));
  }
}

TEST(VelocityResolver, GivesTheSameAnswerAsEachSolverClass) {
  std::mt19937 rng(26);
  for (const MethodInfo& info : methodCatalogue()) {
    for (const JacobianCase& sample : regularCases()) {
      SCOPED_TRACE(std::string(info.key) + ", " + describe(sample));
      const ResolverSettings settings = settingsFor(info.method);
      const Inputs in = randomInputs(rng, info.method, sample.jacobian());
      const VelocitySolution direct = solveDirectly(settings, in);
      const Resolution resolved = solveWithResolver(settings, in);
      ASSERT_TRUE(direct.ok()) << direct.message;
      EXPECT_EQ(resolved.status, direct.status);
      EXPECT_EQ(resolved.method, info.method);
      EXPECT_TRUE(matricesNear(resolved.jointRates, direct.jointRates, 0.0));
      EXPECT_TRUE(matricesNear(resolved.taskError, direct.taskError, 0.0));
      EXPECT_EQ(resolved.rank, sample.rank);
      if (in.extra.rows() > 0) {
        EXPECT_TRUE(matricesNear(resolved.extraError,
                                 in.extra.jacobian * resolved.jointRates - in.extra.desiredRate,
                                 1e-12));
      }
    }
  }
}

TEST(VelocityResolver, NullSpaceLambdaSelectsTheDampedInverse) {
  std::mt19937 rng(27);
  ResolverSettings settings = settingsFor(Method::NullSpace);
  settings.nullSpaceLambda = 0.1;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Inputs in = randomInputs(rng, Method::NullSpace, sample.jacobian());
    const Eigen::MatrixXd inverse = dampedInverse(in.jacobian, 0.1);
    const Eigen::VectorXd expected =
        inverse * in.taskRate +
        (identity(in.jacobian.cols()) - inverse * in.jacobian) * in.secondary;
    const Resolution resolved = solveWithResolver(settings, in);
    EXPECT_TRUE(matricesNear(resolved.jointRates, expected, 1e-9 * scaleOf(expected)));
    EXPECT_TRUE(
        matricesNear(resolved.particularRate, inverse * in.taskRate, 1e-9 * scaleOf(expected)));
  }
}

TEST(VelocityResolver, ReusingOneResolverAcrossSizesGivesFreshAnswers) {
  std::mt19937 rng(28);
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ResolverSettings settings = settingsFor(info.method);
    VelocityResolver resolver(settings);
    Resolution out;
    for (const JacobianCase& sample : regularCases()) {
      const Inputs in = randomInputs(rng, info.method, sample.jacobian());
      resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary, out);
      const Resolution fresh = solveWithResolver(settings, in);
      EXPECT_TRUE(matricesNear(out.jointRates, fresh.jointRates, 0.0)) << describe(sample);
    }
  }
}

TEST(EveryMethod, StaysFiniteAtExactSingularPostures) {
  std::mt19937 rng(29);
  for (const MethodInfo& info : methodCatalogue()) {
    for (const JacobianCase& sample : singularCases()) {
      SCOPED_TRACE(describe(sample));
      const ResolverSettings settings = settingsFor(info.method);
      const Inputs in = randomInputs(rng, info.method, sample.jacobian());
      const Eigen::Index n = in.jacobian.cols();
      const Eigen::Index m = in.jacobian.rows();
      forBothPaths(settings, in, [&](const VelocitySolution& result) {
        ASSERT_EQ(result.jointRates.size(), n);
        ASSERT_EQ(result.taskError.size(), m);
        EXPECT_TRUE(result.jointRates.allFinite());
        EXPECT_TRUE(result.taskError.allFinite());
        EXPECT_TRUE(result.metSingularity);
        EXPECT_EQ(result.rank, sample.rank);
        switch (info.method) {
          case Method::RowRank:
            EXPECT_TRUE(failedWithZeros(result, SolveStatus::SingularMatrix, n, m));
            break;
          case Method::Augmented:
            EXPECT_TRUE(failedWithZeros(result, SolveStatus::KinematicSingularity, n, m));
            break;
          default:
            EXPECT_TRUE(result.ok()) << result.message;
        }
      });
    }
  }
}

TEST(EveryMethod, NonFiniteInputIsInvalidInputWithZeroRates) {
  std::mt19937 rng(30);
  const std::vector<JacobianCase> regular = regularCases();
  for (const MethodInfo& info : methodCatalogue()) {
    for (const JacobianCase& sample : {regular[0], regular[9], regular[40]}) {
      SCOPED_TRACE(describe(sample));
      const Inputs clean = randomInputs(rng, info.method, sample.jacobian());
      Inputs nanJacobian = clean;
      nanJacobian.jacobian(1, 2) = kNaN;
      Inputs nanRate = clean;
      nanRate.taskRate[0] = kNaN;
      Inputs infiniteRate = clean;
      infiniteRate.taskRate[1] = -std::numeric_limits<double>::infinity();
      for (const Inputs& in : {nanJacobian, nanRate, infiniteRate})
        forBothPaths(settingsFor(info.method), in, [&](const VelocitySolution& result) {
          EXPECT_TRUE(failedWithZeros(result, SolveStatus::InvalidInput, in.jacobian.cols(),
                                      in.jacobian.rows()));
        });
    }
  }
}

TEST(EveryMethod, SizeMismatchesThrow) {
  std::mt19937 rng(31);
  const JacobianCase sample = regularCases()[5];
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ResolverSettings settings = settingsFor(info.method);
    const Inputs clean = randomInputs(rng, info.method, sample.jacobian());
    Inputs shortRate = clean;
    shortRate.taskRate.conservativeResize(clean.taskRate.size() - 1);
    Inputs longRate = clean;
    longRate.taskRate.conservativeResize(clean.taskRate.size() + 1);
    longRate.taskRate.tail(1).setZero();
    Inputs emptyJacobian = clean;
    emptyJacobian.jacobian.resize(0, 0);
    emptyJacobian.taskRate.resize(0);
    for (const Inputs& in : {shortRate, longRate, emptyJacobian}) {
      EXPECT_THROW(solveDirectly(settings, in), std::invalid_argument);
      EXPECT_THROW(solveWithResolver(settings, in), std::invalid_argument);
    }
    // Additional rows with the wrong number of columns are refused by the methods that use
    // them and by the resolver, which evaluates the extra error for every method.
    Inputs wideExtra = clean;
    wideExtra.extra = randomTaskBlock(rng, 2, static_cast<int>(clean.jacobian.cols()) + 1, false);
    EXPECT_THROW(solveWithResolver(settings, wideExtra), std::invalid_argument);
    if (info.method == Method::Augmented || info.method == Method::ConfigurationControl) {
      EXPECT_THROW(solveDirectly(settings, wideExtra), std::invalid_argument);
    }
    if (info.method == Method::NullSpace) {
      Inputs shortSecondary = clean;
      shortSecondary.secondary.conservativeResize(clean.secondary.size() - 1);
      EXPECT_THROW(solveDirectly(settings, shortSecondary), std::invalid_argument);
      EXPECT_THROW(solveWithResolver(settings, shortSecondary), std::invalid_argument);
    }
  }
}

TEST(VelocityResolver, RejectsBadSettingsAndKeepsTheOldOnes) {
  VelocityResolver resolver(settingsFor(Method::PseudoInverse));
  ResolverSettings bad = settingsFor(Method::DampedLeastSquares);
  bad.lambda = -0.1;
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  bad = settingsFor(Method::NullSpace);
  bad.nullSpaceLambda = kNaN;
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  bad = settingsFor(Method::ConfigurationControl);
  bad.dampingWeights = Eigen::Vector3d(0.1, -0.1, 0.1);
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  bad.dampingWeights = Eigen::VectorXd();
  bad.mainWeights = Eigen::Vector2d(-1.0, 1.0);
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  EXPECT_THROW(VelocityResolver{bad}, std::invalid_argument);
  EXPECT_EQ(resolver.settings().method, Method::PseudoInverse);
}

TEST(VelocityResolver, KeptMatricesAreEachMethodsMatrices) {
  std::mt19937 rng(34);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd& j = sample.jacobian();
    const Eigen::Index n = j.cols();
    const Eigen::MatrixXd pinv = pseudoInverseFromAnalysis(analyzeJacobian(j));
    const double pinvScale = scaleOf(pinv);
    for (const MethodInfo& info : methodCatalogue()) {
      SCOPED_TRACE(info.key);
      ResolverSettings settings = settingsFor(info.method);
      settings.keepMatrices = true;
      const Inputs in = randomInputs(rng, info.method, j);
      const Resolution out = solveWithResolver(settings, in);
      ASSERT_TRUE(out.ok()) << out.message;
      switch (info.method) {
        case Method::PseudoInverse:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-10 * pinvScale));
          EXPECT_TRUE(matricesNear(out.u.transpose() * out.u, identity(j.rows()), 1e-12));
          EXPECT_TRUE(matricesNear(out.v.transpose() * out.v, identity(n), 1e-12));
          break;
        case Method::RowRank:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-9 * pinvScale));
          break;
        case Method::NullSpace:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-10 * pinvScale));
          EXPECT_TRUE(matricesNear(out.projector, identity(n) - pinv * j, 1e-9));
          break;
        case Method::Augmented: {
          Eigen::MatrixXd ja(n, n);
          ja << j, in.extra.jacobian;
          EXPECT_TRUE(matricesNear(out.augmented, ja, 0.0));
          EXPECT_TRUE(matricesNear(out.inverse * ja, identity(n), 1e-9));
          break;
        }
        case Method::DampedLeastSquares: {
          const Eigen::MatrixXd expected = dampedInverse(j, settings.lambda);
          EXPECT_TRUE(matricesNear(out.inverse, expected, 1e-9 * scaleOf(expected)));
          break;
        }
        case Method::ConfigurationControl: {
          const Eigen::MatrixXd normal =
              j.transpose() * j +
              in.extra.jacobian.transpose() * in.extra.weights.asDiagonal() * in.extra.jacobian +
              0.1 * identity(n);
          EXPECT_TRUE(matricesNear(out.normalMatrix, normal, 1e-12 * scaleOf(normal)));
          EXPECT_TRUE(matricesNear(out.inverse * normal, identity(n), 1e-8));
          break;
        }
      }
    }
  }
}

TEST(VelocityResolver, AFailedSetSettingsLeavesEverySolverAsItWas) {
  // Each bad setting below is valid for the solvers configured before the bad one, so a
  // resolver that applied settings one solver at a time would be left half-changed.
  std::mt19937 rng(35);
  const JacobianCase sample = regularCases()[7];
  const Eigen::MatrixXd& j = sample.jacobian();
  const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ResolverSettings good = settingsFor(info.method);
    const Inputs in = randomInputs(rng, info.method, j);
    VelocityResolver resolver(good);
    const Eigen::VectorXd before =
        resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary).jointRates;

    ResolverSettings bad = good;
    bad.lambda = 0.7;                       // valid, and different
    bad.rankTolerance = 10.0 * scaleOf(j);  // valid, drops every direction
    bad.mainWeights = Eigen::VectorXd::Constant(j.rows(), 4.0);
    bad.nullSpaceLambda = 0.3;
    bad.dampingWeights = Eigen::VectorXd::Constant(j.cols(), -1.0);  // invalid
    EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
    bad.dampingWeights = Eigen::VectorXd();
    bad.nullSpaceLambda = -1.0;  // invalid
    EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);

    EXPECT_EQ(resolver.settings().lambda, good.lambda);
    const Eigen::VectorXd after =
        resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary).jointRates;
    EXPECT_TRUE(matricesNear(after, before, 0.0));
  }
}

TEST(MethodCatalogue, KeysRoundTrip) {
  ASSERT_EQ(methodCatalogue().size(), 6u);
  for (const MethodInfo& info : methodCatalogue()) {
    ASSERT_TRUE(methodFromKey(info.key).has_value()) << info.key;
    EXPECT_EQ(*methodFromKey(info.key), info.method);
    EXPECT_STREQ(methodInfo(info.method).key, info.key);
  }
  EXPECT_FALSE(methodFromKey("PINV").has_value());
}

// The singular values a solver reports as diagnostics (two-row J: a closed form, not an SVD)
// agree with Eigen's JacobiSVD: to rounding for the larger, and to rounding relative to the
// larger for the smaller, also next to a singularity, where the rank must still come out
// right.
TEST(DiagnosticSingularValues, TwoRowClosedFormMatchesTheSvd) {
  std::mt19937 rng(2026);
  DampedLeastSquaresOptions options;
  options.computeSingularValues = true;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  const Eigen::Vector2d rate(0.3, -0.2);
  for (int n : {1, 2, 3, 7, 30}) {
    for (double separation : {1.0, 1e-4, 1e-9, 0.0}) {
      Eigen::MatrixXd jacobian = randomMatrix(rng, 2, n);
      // Row 2 close to a multiple of row 1: sigma_min shrinks with `separation`.
      jacobian.row(1) = 2.0 * jacobian.row(0) + separation * randomVector(rng, n).transpose();
      solver.solve(jacobian, rate, result);
      const Eigen::VectorXd expected = jacobian.jacobiSvd().singularValues();
      ASSERT_EQ(result.singularValues.size(), expected.size()) << "n = " << n;
      const double tolerance = 1e-14 * expected[0];
      for (Eigen::Index i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(result.singularValues[i], expected[i], tolerance)
            << "n = " << n << ", separation " << separation << ", sigma_" << i + 1;
      const int rank = n == 1 ? 1 : (separation == 0.0 ? 1 : 2);
      EXPECT_EQ(result.rank, rank) << "n = " << n << ", separation " << separation;
    }
  }
  // A zero row leaves the other row's length as the only singular value.
  Eigen::MatrixXd zeroRow = Eigen::MatrixXd::Zero(2, 3);
  zeroRow.row(1) << 3.0, 0.0, 4.0;
  solver.solve(zeroRow, rate, result);
  EXPECT_DOUBLE_EQ(result.singularValues[0], 5.0);
  EXPECT_EQ(result.singularValues[1], 0.0);
  EXPECT_EQ(result.rank, 1);
}

}  // namespace
}  // namespace redlab
