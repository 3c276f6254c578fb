// Singularity-robust task priority (Chiaverini 1997): q-dot = J_lambda x-dot + P (J_c)_lambda
// z-dot; exact on the main task at lambda = 0, finite at the algorithmic singularity, and the
// null-space method when J_c = I.

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Core>

#include "beyond_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/singularity_robust_priority.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using samples::matricesNear;

TEST(SingularityRobustPriority, MatchesItsFormulaAndMeetsTheMainTaskOnRandomArms) {
  for (int n : beyond::jointCounts()) {
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      const beyond::RandomCase c = beyond::randomCase(n, seed);
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed * 31u + static_cast<std::uint32_t>(n));
      TaskBlock extra;
      const int k = 1 + samples::uniformIndex(rng, n - 1);
      extra.jacobian = samples::randomMatrix(rng, k, n);
      extra.desiredRate = samples::randomVector(rng, k, -0.5, 0.5);
      extra.weights = Eigen::VectorXd::Ones(k);
      const Eigen::VectorXd xdot = samples::randomVector(rng, 2, -0.5, 0.5);
      SingularityRobustPriorityResult result;
      SingularityRobustPrioritySolver{}.solve(c.jacobian, xdot, extra, result);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(matricesNear(c.jacobian * result.jointRates, xdot, 1e-9));
      const Eigen::MatrixXd jPlus = beyond::referencePseudoInverse(c.jacobian);
      const Eigen::MatrixXd p = checks::identity(n) - jPlus * c.jacobian;
      const Eigen::VectorXd expected =
          jPlus * xdot + p * beyond::referencePseudoInverse(extra.jacobian) * extra.desiredRate;
      EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-7));

      // Damped: J_lambda = J^T (J J^T + lambda^2 I)^-1 in both places.
      SingularityRobustPriorityOptions options;
      options.lambda = 0.2;
      SingularityRobustPriorityResult damped;
      SingularityRobustPrioritySolver(options).solve(c.jacobian, xdot, extra, damped);
      const Eigen::VectorXd dampedExpected =
          checks::dampedInverse(c.jacobian, 0.2) * xdot +
          p * checks::dampedInverse(extra.jacobian, 0.2) * extra.desiredRate;
      EXPECT_TRUE(matricesNear(damped.jointRates, dampedExpected, 1e-7));
    }
  }
}

TEST(SingularityRobustPriority, IsTheNullSpaceMethodWithTheJointsTask) {
  // J_c = I and z-dot = v: q-dot = J^+ x-dot + (I - J^+ J) v, Eq. 2.19.
  const samples::SampleProblem problem = samples::prrProblem();
  const Eigen::VectorXd v = Eigen::Vector3d(0.2, -0.1, 0.4);
  TaskBlock joints;
  joints.jacobian = Eigen::MatrixXd::Identity(3, 3);
  joints.desiredRate = v;
  joints.weights = Eigen::VectorXd::Ones(3);
  SingularityRobustPriorityResult result;
  SingularityRobustPrioritySolver{}.solve(problem.jacobian, problem.taskRate, joints, result);
  const NullSpaceProjectionResult nullSpace =
      NullSpaceProjectionSolver{}.solve(problem.jacobian, problem.taskRate, v);
  EXPECT_TRUE(matricesNear(result.jointRates, nullSpace.jointRates, 1e-12));
}

TEST(SingularityRobustPriority, StaysFiniteAtTheAlgorithmicSingularityOfExample23) {
  const Eigen::VectorXd q = samples::posture(0.25, kPi / 2, kPi / 3);
  const Eigen::MatrixXd j = endEffectorJacobian(prrArm(), q, TaskSpace::Position);
  const Eigen::VectorXd xdot = Eigen::Vector2d(0.5, 0.0);
  SingularityRobustPriorityResult result;
  SingularityRobustPrioritySolver{}.solve(j, xdot, checks::orientationTask(), result);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(matricesNear(j * result.jointRates, xdot, 1e-12));
  EXPECT_LT(samples::maxAbs(result.jointRates), 10.0);
}

}  // namespace
}  // namespace redlab
