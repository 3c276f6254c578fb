// Task priority (Nakamura, Hanafusa and Yoshikawa 1987): the main task is met exactly, the
// secondary one whenever J_c P has full row rank, and the answer is the paper's formula.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "beyond_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/task_priority.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using samples::matricesNear;

TaskBlock priorityRows(std::mt19937& rng, int rows, int n) {
  TaskBlock block;
  block.name = "random rows";
  block.jacobian = samples::randomMatrix(rng, rows, n);
  block.desiredRate = samples::randomVector(rng, rows, -0.5, 0.5);
  block.weights = Eigen::VectorXd::Ones(rows);
  return block;
}

int referenceRank(const Eigen::MatrixXd& a) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  svd.setThreshold(1e-9);
  return static_cast<int>(svd.rank());
}

TEST(TaskPriority, MeetsTheMainTaskAndTheSecondaryWhenJcPHasFullRowRank) {
  for (int n : beyond::jointCounts()) {
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      const beyond::RandomCase c = beyond::randomCase(n, seed);
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed + 100u * static_cast<std::uint32_t>(n));
      const int k = 1 + samples::uniformIndex(rng, n - 2);  // 1 ... n - m rows
      const TaskBlock extra = priorityRows(rng, k, n);
      const Eigen::VectorXd xdot = samples::randomVector(rng, 2, -0.5, 0.5);
      TaskPrioritySolver solver;
      TaskPriorityResult result;
      solver.solve(c.jacobian, xdot, extra, result);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_TRUE(matricesNear(c.jacobian * result.jointRates, xdot, 1e-9));
      const Eigen::MatrixXd jPlus = beyond::referencePseudoInverse(c.jacobian);
      const Eigen::MatrixXd p = checks::identity(n) - jPlus * c.jacobian;
      const Eigen::MatrixXd jcp = extra.jacobian * p;
      ASSERT_EQ(result.secondaryRank, referenceRank(jcp));
      if (result.secondaryFullRank) {
        EXPECT_TRUE(matricesNear(extra.jacobian * result.jointRates, extra.desiredRate, 1e-7));
      }
      const Eigen::VectorXd expected =
          jPlus * xdot +
          beyond::referencePseudoInverse(jcp) * (extra.desiredRate - extra.jacobian * jPlus * xdot);
      EXPECT_TRUE(matricesNear(result.jointRates, expected, 1e-7));
    }
  }
}

TEST(TaskPriority, EqualsTheAugmentedJacobianWhereJaIsRegular) {
  // Example 2.3: PRR with phi = q2 + q3 at a regular posture; both tasks are met, so the
  // unique answer is J_a^-1 [x-dot; z-dot].
  const samples::SampleProblem problem = samples::prrProblem();
  const TaskBlock orientation = checks::orientationTask();
  TaskPriorityResult priority;
  TaskPrioritySolver{}.solve(problem.jacobian, problem.taskRate, orientation, priority);
  const AugmentedJacobianResult augmented =
      AugmentedJacobianSolver{}.solve(problem.jacobian, problem.taskRate, orientation);
  ASSERT_TRUE(augmented.ok());
  EXPECT_TRUE(matricesNear(priority.jointRates, augmented.jointRates, 1e-12));
  EXPECT_EQ(priority.secondaryRank, 1);
}

TEST(TaskPriority, StaysFiniteAtTheAlgorithmicSingularityOfExample23) {
  // At q2 = pi/2, det J_a = l2 cos q2 = 0 while J_e has full rank: augmented fails, priority
  // gives up the secondary task (rank of J_c P is 0) and still meets the main one.
  ArmModel arm = prrArm();
  const Eigen::VectorXd q = samples::posture(0.25, kPi / 2, kPi / 3);
  const Eigen::MatrixXd j = endEffectorJacobian(arm, q, TaskSpace::Position);
  const Eigen::VectorXd xdot = Eigen::Vector2d(0.5, 0.0);
  const TaskBlock orientation = checks::orientationTask();
  EXPECT_FALSE(AugmentedJacobianSolver{}.solve(j, xdot, orientation).ok());
  TaskPriorityResult result;
  TaskPrioritySolver{}.solve(j, xdot, orientation, result);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result.jointRates.allFinite());
  EXPECT_LT(result.secondaryRank, 1);
  EXPECT_FALSE(result.secondaryFullRank);
  EXPECT_TRUE(matricesNear(j * result.jointRates, xdot, 1e-12));
}

TEST(TaskPriority, DampingKeepsTheMainTaskExactWithTheJointsTask) {
  // J_c = I gives J_c P = P, rank-deficient by construction; lambda > 0 keeps the answer
  // independent of rounding and the correction inside the null space of J_e.
  const samples::SampleProblem problem = samples::prrProblem();
  TaskBlock joints;
  joints.jacobian = Eigen::MatrixXd::Identity(3, 3);
  joints.desiredRate = Eigen::Vector3d(0.1, -0.2, 0.3);
  joints.weights = Eigen::VectorXd::Ones(3);
  TaskPriorityOptions options;
  options.lambda = 0.1;
  options.keepMatrices = true;
  TaskPriorityResult result;
  TaskPrioritySolver(options).solve(problem.jacobian, problem.taskRate, joints, result);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(matricesNear(problem.jacobian * result.jointRates, problem.taskRate, 1e-12));
  // The rank of P (n - m = 1, or more by rounding) is what the λ = 0 answer would hang on.
  EXPECT_TRUE(matricesNear(result.projectedTask, result.projector, 1e-15));
  // The damped inverse is A^T (A A^T + lambda^2 I)^-1.
  const Eigen::MatrixXd a = result.projectedTask;
  const Eigen::MatrixXd damped =
      a.transpose() * (a * a.transpose() + 0.01 * checks::identity(3)).inverse();
  EXPECT_TRUE(matricesNear(result.projectedInverse, damped, 1e-12));
}

TEST(TaskPriority, InactiveRowsAreLeftOutAndNoRowsMeansPinv) {
  const samples::SampleProblem problem = samples::prrProblem();
  TaskBlock orientation = checks::orientationTask();
  orientation.weights[0] = 0.0;
  TaskPriorityResult result;
  TaskPrioritySolver{}.solve(problem.jacobian, problem.taskRate, orientation, result);
  EXPECT_EQ(result.secondaryRows, 0);
  const Eigen::VectorXd pinv = beyond::referencePseudoInverse(problem.jacobian) * problem.taskRate;
  EXPECT_TRUE(matricesNear(result.jointRates, pinv, 1e-12));
}

TEST(TaskPriority, RefusesANegativeLambda) {
  TaskPriorityOptions options;
  options.lambda = -0.1;
  EXPECT_THROW(TaskPrioritySolver{options}, std::invalid_argument);
}

}  // namespace
}  // namespace redlab
