// The damped least-squares solver (Eq. 2.43-2.48): Eq. 2.47 evaluated independently, the limit
// lambda -> 0, the gain bound 1/(2 lambda), lambda = 0 at a singularity, and the diagnostic
// singular values every solver reports (shown here through this solver).

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "matrix_assertions.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::allCases;
using checks::dampedInverse;
using checks::describe;
using checks::failedWithZeros;
using checks::JacobianCase;
using checks::regularCases;
using checks::scaleOf;
using checks::singularCases;
using samples::matricesNear;
using samples::maxAbs;
using samples::randomMatrix;
using samples::randomVector;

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

// det J J^T is formed as a c - b^2 where the rows are far from parallel and from a second pass
// where they are not (the switch at det = a c / 16, an angle of 14.5 degrees between the rows):
// on both sides of the switch, and for rows of very different lengths, sigma_min keeps the
// SVD's accuracy relative to itself, not only to sigma_max.
TEST(DiagnosticSingularValues, TwoRowClosedFormIsAccurateOnBothSidesOfItsSwitch) {
  std::mt19937 rng(2027);
  DampedLeastSquaresOptions options;
  options.computeSingularValues = true;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  const Eigen::Vector2d rate(0.3, -0.2);
  for (int n : {2, 3, 20}) {
    for (double lengthRatio : {1.0, 1e-3, 1e3}) {
      for (int degrees = 2; degrees <= 40; degrees += 2) {
        const Eigen::VectorXd first = randomVector(rng, n);
        Eigen::VectorXd across = randomVector(rng, n);
        across -= across.dot(first) / first.squaredNorm() * first;
        const double angle = degrees * std::acos(-1.0) / 180.0;
        Eigen::MatrixXd jacobian(2, n);
        jacobian.row(0) = first.transpose();
        jacobian.row(1) =
            lengthRatio * first.norm() *
            (std::cos(angle) * first.normalized() + std::sin(angle) * across.normalized())
                .transpose();
        solver.solve(jacobian, rate, result);
        const Eigen::VectorXd expected = jacobian.jacobiSvd().singularValues();
        ASSERT_EQ(result.singularValues.size(), 2);
        const std::string label = "n = " + std::to_string(n) + ", ratio " +
                                  std::to_string(lengthRatio) + ", " + std::to_string(degrees) +
                                  " degrees";
        EXPECT_NEAR(result.singularValues[0], expected[0], 1e-14 * expected[0]) << label;
        EXPECT_NEAR(result.singularValues[1], expected[1], 1e-13 * expected[1]) << label;
        EXPECT_EQ(result.rank, 2) << label;
      }
    }
  }
}

// The planar position task takes a one-pass path that tests finiteness through the sums of
// squares instead of scanning the entries; every position of a NaN or an infinity must still
// be caught, and finite entries whose squares overflow must not be mistaken for NaN input.
TEST(DampedLeastSquaresSolver, TwoRowPathCatchesEveryNonFiniteEntry) {
  std::mt19937 rng(77);
  DampedLeastSquaresOptions options;
  options.computeSingularValues = true;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  const double infinity = std::numeric_limits<double>::infinity();
  for (int n : {3, 7}) {
    const Eigen::MatrixXd clean = randomMatrix(rng, 2, n);
    const Eigen::VectorXd rate = randomVector(rng, 2);
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), infinity, -infinity}) {
      for (Eigen::Index k = 0; k < clean.size(); ++k) {
        Eigen::MatrixXd jacobian = clean;
        jacobian(k) = bad;
        solver.solve(jacobian, rate, result);
        EXPECT_TRUE(failedWithZeros(result, SolveStatus::InvalidInput, n, 2))
            << "n = " << n << ", entry " << k << " = " << bad;
      }
      for (Eigen::Index k = 0; k < 2; ++k) {
        Eigen::VectorXd badRate = rate;
        badRate[k] = bad;
        solver.solve(clean, badRate, result);
        EXPECT_TRUE(failedWithZeros(result, SolveStatus::InvalidInput, n, 2))
            << "n = " << n << ", rate entry " << k << " = " << bad;
      }
    }
    // +inf and -inf in the two rate entries cancel to NaN in their sum: still caught.
    solver.solve(clean, Eigen::Vector2d(infinity, -infinity), result);
    EXPECT_TRUE(failedWithZeros(result, SolveStatus::InvalidInput, n, 2));
    // Finite, but J J^T overflows: not invalid input, a singular damped matrix.
    solver.solve(1e200 * clean, rate, result);
    EXPECT_TRUE(failedWithZeros(result, SolveStatus::SingularMatrix, n, 2)) << "n = " << n;
    // Back to a clean input, the solver answers again.
    solver.solve(clean, rate, result);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(matricesNear(result.jointRates, dampedInverse(clean, 0.1) * rate, 1e-12));
  }
}

}  // namespace
}  // namespace redlab
