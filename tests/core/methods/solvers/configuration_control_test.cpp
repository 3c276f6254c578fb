// The configuration control solver (Eq. 2.55-2.59): Eq. 2.59 evaluated independently for any
// number of additional rows, the joint-space and task-space forms agree, inactive rows change
// nothing, its special cases (no extra rows, default weights, no damping) and weight checks.

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "matrix_assertions.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::allCases;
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
using samples::randomVector;
using Form = ConfigurationControlOptions::Form;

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

}  // namespace
}  // namespace redlab
