// The full-row-rank pseudo-inverse solver (Eq. 2.18): the pseudo-inverse at full rank, and
// SingularMatrix with zero rates (never NaN) when J loses rank.

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::describe;
using checks::failedWithZeros;
using checks::JacobianCase;
using checks::regularCases;
using checks::scaleOf;
using checks::singularCases;
using samples::matricesNear;
using samples::randomVector;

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

}  // namespace
}  // namespace redlab
