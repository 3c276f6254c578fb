// The resolver, warmed up once, dispatches every method of the catalogue without touching the
// heap, also with the obstacle task's rows stacked as a run stacks them.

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

using ResolveCase = std::tuple<Case, Method>;

class WarmResolve : public ::testing::TestWithParam<ResolveCase> {
 protected:
  Problem p = makeProblem(std::get<0>(GetParam()).joints);
};

TEST_P(WarmResolve, EveryMethod) {
  const Method method = std::get<1>(GetParam());
  const MethodInfo& info = methodInfo(method);
  ResolverSettings settings;
  settings.method = method;
  settings.computeSingularValues = std::get<0>(GetParam()).singularValues;
  VelocityResolver resolver(settings);
  // Augmented needs exactly r = n - m task rows (Eq. 2.36); the others take the orientation.
  const TaskBlock& extra = info.needsRedundancyRows ? p.lastJoints : p.orientation;
  const Eigen::VectorXd noSecondary;
  const Eigen::VectorXd& secondary = info.usesSecondaryVector ? p.secondary : noSecondary;
  ArmModel limited = p.arm;
  for (Joint& joint : limited.joints)
    joint.limits = JointLimits{-100.0, 100.0, 0.0};
  constexpr double kTimeStep = 0.01;
  Resolution out;
  expectNoAllocationsAfterWarmUp([&] {
    if (info.usesJointLimits)
      resolver.beginStep(limited, p.q, kTimeStep);
    resolver.resolve(p.jacobian, p.taskRate, extra, secondary, out);
  });
  EXPECT_TRUE(out.ok()) << out.message;
}

std::vector<Method> catalogueMethods() {
  std::vector<Method> methods;
  for (const MethodInfo& info : methodCatalogue())
    methods.push_back(info.method);
  return methods;
}

std::string resolveCaseName(const ::testing::TestParamInfo<ResolveCase>& info) {
  const ::testing::TestParamInfo<Case> sizeInfo(std::get<0>(info.param), info.index);
  return caseName(sizeInfo) + "_" + methodInfo(std::get<1>(info.param)).key;
}

INSTANTIATE_TEST_SUITE_P(Sizes, WarmResolve,
                         ::testing::Combine(warmCases(), ::testing::ValuesIn(catalogueMethods())),
                         resolveCaseName);

// Step 4 of a run with obstacle avoidance, as runTrajectory() repeats it: the task's critical
// points and rows, the stacking (whose name "orientation + obstacles" is too long for the
// small-string buffer) and configuration control. n = 3 is Example 2.9's arm; n = 20 has ten
// obstacles on its frame points, so every pair is active.
class WarmObstacleStep : public ::testing::TestWithParam<int> {};

TEST_P(WarmObstacleStep, ResolveRatesWithTheObstacleTask) {
  const int n = GetParam();
  RedundancyProblem problem;
  Eigen::VectorXd q;
  std::vector<Obstacle> obstacles;
  if (n == 3) {
    problem.model = prrArm();
    q = Eigen::Vector3d(0.2, 0.2, 0.3);  // link 2 passes 0.08 m from the centre
    Obstacle obstacle;
    obstacle.centre = Eigen::Vector2d(0.6, 0.0);
    obstacle.radius = 0.15;
    obstacle.links = {1};
    obstacles.push_back(obstacle);
  } else {
    problem.model = samples::randomArm(17, n);
    q = Eigen::VectorXd::Constant(n, 0.1);
    const Eigen::Matrix2Xd points = framePoints(problem.model, q);
    for (int j = 0; j < 10; ++j) {
      Obstacle obstacle;
      obstacle.centre = points.col(1 + j);
      obstacle.radius = 0.05;
      obstacles.push_back(obstacle);
    }
  }
  problem.settings.method = Method::ConfigurationControl;
  problem.tasks.push_back(std::make_shared<OrientationTask>(0.0));
  problem.tasks.push_back(std::make_shared<ObstacleAvoidanceTask>(1000.0));
  ResolverSettings settings = problem.settings;
  settings.computeSingularValues = true;
  VelocityResolver resolver(settings);
  const Eigen::VectorXd taskRate = Eigen::Vector2d(0.1, 0.0);
  RateStep step;
  expectNoAllocationsAfterWarmUp(
      [&] { resolveRates(problem, obstacles, resolver, q, taskRate, step); });
  EXPECT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_GT(step.blocks[1].activeRows(), 0);
  EXPECT_EQ(step.extra.name, "orientation + obstacles");
}

INSTANTIATE_TEST_SUITE_P(Sizes, WarmObstacleStep, ::testing::Values(3, 20),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "n" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace redlab
