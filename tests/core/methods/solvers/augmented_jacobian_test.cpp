// The augmented Jacobian solver (Eq. 2.33-2.36): q-dot = J_a^-1 [x-dot; z-dot] meets both tasks,
// the weights play no part, algorithmic and kinematic singularities are told apart, and the
// number of extra rows must be r = n - m.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::augmentingRows;
using checks::describe;
using checks::failedWithZeros;
using checks::identity;
using checks::JacobianCase;
using checks::kNaN;
using checks::randomTaskBlock;
using checks::regularCases;
using checks::scaleOf;
using checks::settingsFor;
using checks::singularCases;
using samples::matricesNear;
using samples::maxAbs;
using samples::randomMatrix;
using samples::randomVector;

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

}  // namespace
}  // namespace redlab
