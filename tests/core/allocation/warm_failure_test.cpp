// A failing solve reports its message without allocating once it has failed before, and so does
// the first singular posture a warmed-up controller meets.

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "allocation_counter.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "redlab/methods/solvers/selectively_damped.h"
#include "redlab/methods/solvers/singularity_robust_priority.h"
#include "redlab/methods/solvers/task_priority.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"

#include "sample_arms.h"

namespace redlab {
namespace {

using namespace allocation;

// Failure results carry a message; after the first failure its storage must be reused too.
class WarmFailure : public ::testing::Test {
 protected:
  ArmModel arm = prrArm();
  // Example 2.2 (b): links stretched along y, J_e has rank 1.
  Eigen::VectorXd q = Eigen::Vector3d(0.25, kPi / 2.0, 0.0);
  Eigen::MatrixXd jacobian = endEffectorJacobian(arm, q);
  Eigen::VectorXd taskRate = Eigen::Vector2d(0.5, 0.0);
};

TEST_F(WarmFailure, RowRankAtTheSingularPosture) {
  RowRankPseudoInverseSolver solver;
  RowRankResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, result); });
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
}

TEST_F(WarmFailure, UndampedLeastSquaresAtTheSingularPosture) {
  DampedLeastSquaresOptions options;
  options.lambda = 0.0;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, result); });
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
}

TEST_F(WarmFailure, AugmentedAtTheSingularPosture) {
  TaskBlock orientation;
  OrientationTask(0.0).evaluate(arm, q, {}, orientation);
  AugmentedJacobianSolver solver;
  AugmentedJacobianResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, orientation, result); });
  EXPECT_EQ(result.status, SolveStatus::KinematicSingularity);
}

TEST_F(WarmFailure, ResolverRowRankAtTheSingularPosture) {
  ResolverSettings settings;
  settings.method = Method::RowRank;
  VelocityResolver resolver(settings);
  const TaskBlock none;
  const Eigen::VectorXd noSecondary;
  Resolution out;
  expectNoAllocationsAfterWarmUp(
      [&] { resolver.resolve(jacobian, taskRate, none, noSecondary, out); });
  EXPECT_EQ(out.status, SolveStatus::SingularMatrix);
}

TEST_F(WarmFailure, ConfigurationControlWithoutDamping) {
  ConfigurationControlOptions options;
  options.dampingWeights = Eigen::Vector3d::Zero();
  ConfigurationControlSolver solver(options);
  ConfigurationControlResult result;
  const TaskBlock none;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, none, result); });
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
}

// A controller warms up at a regular posture; the first singular posture it meets later must
// not allocate either, which is why every result reserves its message storage on first use.
// (The augmented method is left out: its first singular J_a sizes the SVD it uses to tell a
// kinematic from an algorithmic singularity.)
class FirstSingularity : public WarmFailure {
 protected:
  // Example 2.2 (a), a regular posture of the same arm.
  Eigen::MatrixXd regularJacobian =
      endEffectorJacobian(arm, Eigen::Vector3d(0.25, kPi / 12.0, kPi / 3.0));

  template <typename Solve>
  void expectNoAllocationsAtTheFirstSingularity(Solve&& solve) {
    ASSERT_TRUE(solve(regularJacobian));
    bool solved = true;
    const AllocationCount count = countAllocations([&] { solved = solve(jacobian); });
    EXPECT_FALSE(solved);
    EXPECT_EQ(count.operatorNew, 0);
    EXPECT_EQ(count.malloc, 0);
  }
};

TEST_F(FirstSingularity, RowRank) {
  RowRankPseudoInverseSolver solver;
  RowRankResult result;
  expectNoAllocationsAtTheFirstSingularity([&](const Eigen::MatrixXd& j) {
    solver.solve(j, taskRate, result);
    return result.ok();
  });
}

TEST_F(FirstSingularity, UndampedLeastSquares) {
  DampedLeastSquaresOptions options;
  options.lambda = 0.0;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  expectNoAllocationsAtTheFirstSingularity([&](const Eigen::MatrixXd& j) {
    solver.solve(j, taskRate, result);
    return result.ok();
  });
}

TEST_F(FirstSingularity, ConfigurationControlWithoutDamping) {
  ConfigurationControlOptions options;
  options.dampingWeights = Eigen::Vector3d::Zero();
  ConfigurationControlSolver solver(options);
  ConfigurationControlResult result;
  // With the orientation row [0 1 1], S = [J_e; J_c] is square: regular at Example 2.2 (a),
  // singular where J_e loses rank.
  TaskBlock orientation;
  OrientationTask(0.0).evaluate(arm, q, {}, orientation);
  expectNoAllocationsAtTheFirstSingularity([&](const Eigen::MatrixXd& j) {
    solver.solve(j, taskRate, orientation, result);
    return result.ok();
  });
}

}  // namespace
}  // namespace redlab
