// Each solver, warmed up once, solves again and again without touching the heap, so that a
// control cycle (J_e, then one velocity solve) can run in a real-time loop.

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "allocation_cases.h"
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

class WarmSolve : public ::testing::TestWithParam<Case> {
 protected:
  bool singularValues() const { return GetParam().singularValues; }
  Problem p = makeProblem(GetParam().joints);
};

TEST_P(WarmSolve, EndEffectorJacobian) {
  Eigen::MatrixXd jacobian;
  for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation})
    expectNoAllocationsAfterWarmUp([&] { endEffectorJacobian(p.arm, p.q, space, jacobian); });
}

TEST_P(WarmSolve, PseudoInverse) {
  PseudoInverseSolver solver;
  PseudoInverseResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, RowRank) {
  RowRankOptions options;
  options.computeSingularValues = singularValues();
  RowRankPseudoInverseSolver solver(options);
  RowRankResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, NullSpaceExactAndDamped) {
  for (double lambda : {0.0, 0.1}) {
    NullSpaceProjectionOptions options;
    options.lambda = lambda;
    NullSpaceProjectionSolver solver(options);
    NullSpaceProjectionResult result;
    expectNoAllocationsAfterWarmUp(
        [&] { solver.solve(p.jacobian, p.taskRate, p.secondary, result); });
    EXPECT_TRUE(result.ok()) << result.message;
  }
}

TEST_P(WarmSolve, Augmented) {
  AugmentedJacobianOptions options;
  options.computeSingularValues = singularValues();
  AugmentedJacobianSolver solver(options);
  AugmentedJacobianResult result;
  expectNoAllocationsAfterWarmUp(
      [&] { solver.solve(p.jacobian, p.taskRate, p.lastJoints, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, DampedLeastSquares) {
  DampedLeastSquaresOptions options;
  options.computeSingularValues = singularValues();
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

// The orientation row alone leaves m + 1 < n rows (task-space form for n = 20); all joints as
// a task gives m + n > n rows (joint-space form), so both factorisations are covered.
TEST_P(WarmSolve, ConfigurationControlInBothForms) {
  ConfigurationControlOptions options;
  options.computeSingularValues = singularValues();
  for (const TaskBlock* extra : {&p.orientation, &p.allJoints}) {
    ConfigurationControlSolver solver(options);
    ConfigurationControlResult result;
    expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, *extra, result); });
    EXPECT_TRUE(result.ok()) << result.message;
  }
}

// The methods beyond chapter 2, with one secondary row (the orientation) where they take one,
// undamped and damped, as a run of the book's arms solves them at every step.
template <typename Solver, typename Options, typename Result>
void expectPriorityMethodAllocatesNothing(const Problem& p) {
  for (double lambda : {0.0, 0.05}) {
    Options options;
    options.lambda = lambda;
    Solver solver(options);
    Result result;
    expectNoAllocationsAfterWarmUp(
        [&] { solver.solve(p.jacobian, p.taskRate, p.orientation, result); });
    EXPECT_TRUE(result.ok()) << result.message;
  }
}

TEST_P(WarmSolve, TaskPriority) {
  expectPriorityMethodAllocatesNothing<TaskPrioritySolver, TaskPriorityOptions, TaskPriorityResult>(
      p);
}

TEST_P(WarmSolve, SingularityRobustPriority) {
  expectPriorityMethodAllocatesNothing<SingularityRobustPrioritySolver,
                                       SingularityRobustPriorityOptions,
                                       SingularityRobustPriorityResult>(p);
}

// The weights are formed from the posture at every step too.
TEST_P(WarmSolve, WeightedLeastNormWithItsWeights) {
  ArmModel limited = p.arm;
  for (Joint& joint : limited.joints)
    joint.limits = JointLimits{-100.0, 100.0, 0.0};
  JointLimitWeights weights;
  WeightedLeastNormSolver solver;
  WeightedLeastNormResult result;
  expectNoAllocationsAfterWarmUp([&] {
    computeJointLimitWeights(limited, p.q, nullptr, weights);
    solver.solve(p.jacobian, p.taskRate, weights.weights, result);
  });
  EXPECT_TRUE(weights.ok()) << weights.message;
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, SelectivelyDamped) {
  SelectivelyDampedSolver solver;
  SelectivelyDampedResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

// Wide bounds take one pass; tight ones saturate joints until J W loses rank (its worst case).
TEST_P(WarmSolve, SaturationInNullSpaceOnePassAndWorstCase) {
  const int n = static_cast<int>(p.jacobian.cols());
  for (double bound : {100.0, 1e-4}) {
    const Eigen::VectorXd upper = Eigen::VectorXd::Constant(n, bound);
    const Eigen::VectorXd lower = -upper;
    SaturationInNullSpaceSolver solver;
    SaturationInNullSpaceResult result;
    expectNoAllocationsAfterWarmUp(
        [&] { solver.solve(p.jacobian, p.taskRate, lower, upper, result); });
    EXPECT_TRUE(result.ok()) << result.message;
    EXPECT_EQ(result.iterations > 1, bound < 1.0);
  }
}

// Every method of the catalogue, each a test of its own so that a failure names the method
// that allocates. A method that reads the joint limits begins each step from the posture, as
// the live loop and runTrajectory() do, and that step must not allocate either.
INSTANTIATE_TEST_SUITE_P(Sizes, WarmSolve, warmCases(), caseName);

}  // namespace
}  // namespace redlab
