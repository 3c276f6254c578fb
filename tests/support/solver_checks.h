#pragma once
/// \file
/// The Jacobians the velocity-solver tests solve with (regular and rank-deficient, with their
/// ranks), reference formulas evaluated independently of the core, random task rows, and the
/// check that a failed solve left finite zeros. Shared by tests/core/methods/solvers/*_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"

namespace redlab::checks {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// max(1, max |a_ij|): the scale relative tolerances are taken against.
inline double scaleOf(const Eigen::MatrixXd& a) {
  return std::max(1.0, samples::maxAbs(a));
}

/// The n x n identity.
inline Eigen::MatrixXd identity(Eigen::Index n) {
  return Eigen::MatrixXd::Identity(n, n);
}

/// (J^T J + lambda^2 I)^-1 J^T with an n x n solve (Eq. 2.47, 2.96).
inline Eigen::MatrixXd dampedInverse(const Eigen::MatrixXd& j, double lambda) {
  const Eigen::MatrixXd normal = j.transpose() * j + lambda * lambda * identity(j.cols());
  return normal.partialPivLu().solve(j.transpose());
}

/// phi = q2 + q3 of the PRR arm at z-dot = pi/12 (Example 2.3), built by hand so that a test
/// does not depend on the task classes.
inline TaskBlock orientationTask() {
  TaskBlock block;
  block.name = "orientation";
  block.jacobian = Eigen::RowVector3d(0.0, 1.0, 1.0);
  block.desiredRate = Eigen::VectorXd::Constant(1, kPi / 12);
  block.weights = Eigen::VectorXd::Ones(1);
  return block;
}

/// A block of `rows` random task rows; with `someInactive` every third row has weight zero.
inline TaskBlock randomTaskBlock(std::mt19937& rng, int rows, int n, bool someInactive) {
  TaskBlock block;
  block.name = "random rows";
  block.jacobian = samples::randomMatrix(rng, rows, n);
  block.desiredRate = samples::randomVector(rng, rows);
  block.weights = samples::randomVector(rng, rows, 0.1, 10.0);
  if (someInactive)
    for (int i = 0; i < rows; i += 3)
      block.weights[i] = 0.0;
  return block;
}

/// Exactly r = n - m random rows, as the augmented Jacobian needs.
inline TaskBlock augmentingRows(std::mt19937& rng, const Eigen::MatrixXd& je) {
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

/// A sample arm's Jacobian as a case, labelled with its task space.
inline JacobianCase fromSample(const samples::PostureSample& sample) {
  return {sample.label + (sample.space == TaskSpace::Position ? ", position" : ", pose"),
          sample.jacobian(), sample.rank};
}

/// Full-row-rank cases: random arms in both task spaces (m = 2, 3), then random matrices with
/// m = 1, 4 and 6 rows, so that the solvers' paths for other task sizes are exercised too.
inline std::vector<JacobianCase> regularCases() {
  std::vector<JacobianCase> cases;
  for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation})
    for (const samples::PostureSample& sample : samples::regularSamples(space))
      cases.push_back(fromSample(sample));
  std::mt19937 rng(900);
  for (int m : {1, 4, 6}) {
    for (int n : {m + 1, m + 5, 30}) {
      cases.push_back({"random " + std::to_string(m) + " x " + std::to_string(n) + " matrix",
                       samples::randomMatrix(rng, m, n), m});
    }
  }
  return cases;
}

/// Rank-deficient cases: the singular arm postures, a zero row vector (rank 0) and 4 x n
/// matrices whose last two rows repeat or combine the first two (rank 2).
inline std::vector<JacobianCase> singularCases() {
  std::vector<JacobianCase> cases;
  for (const samples::PostureSample& sample : samples::singularSamples())
    cases.push_back(fromSample(sample));
  std::mt19937 rng(901);
  for (int n : {2, 9, 30})
    cases.push_back({"zero 1 x " + std::to_string(n) + " matrix", Eigen::MatrixXd::Zero(1, n), 0});
  for (int n : {5, 12, 30}) {
    Eigen::MatrixXd a = samples::randomMatrix(rng, 4, n);
    a.row(2) = a.row(0);
    a.row(3) = 2.0 * a.row(0) - a.row(1);
    cases.push_back({"rank-2 4 x " + std::to_string(n) + " matrix", a, 2});
  }
  return cases;
}

/// regularCases() followed by singularCases().
inline std::vector<JacobianCase> allCases() {
  std::vector<JacobianCase> cases = regularCases();
  for (const JacobianCase& c : singularCases())
    cases.push_back(c);
  return cases;
}

/// The label SCOPED_TRACE prints for a case.
inline const std::string& describe(const JacobianCase& c) {
  return c.label;
}

/// Resolver settings for `method` with lambda = 0.05 and singular values computed.
inline ResolverSettings settingsFor(Method method) {
  ResolverSettings settings;
  settings.method = method;
  settings.lambda = 0.05;
  settings.nullSpaceLambda = 0.0;
  settings.computeSingularValues = true;
  return settings;
}

/// Succeeds when the solve failed with `expected` and left finite zeros of the right sizes.
inline ::testing::AssertionResult failedWithZeros(const VelocitySolution& result,
                                                  SolveStatus expected, Eigen::Index n,
                                                  Eigen::Index m) {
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

}  // namespace redlab::checks
