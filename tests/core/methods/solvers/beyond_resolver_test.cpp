// The methods beyond chapter 2 through VelocityResolver and a run: their step state (wln's
// weights, the sns box) comes from beginStep(), and a whole trajectory keeps the sns box and
// stops with wln at a limit.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/motion/trajectory.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

ResolverSettings beyondSettings(Method method) {
  ResolverSettings settings;
  settings.method = method;
  settings.keepMatrices = true;
  settings.computeSingularValues = true;
  return settings;
}

TEST(BeyondResolver, EveryNewMethodIsDescribedAndSolvesThroughTheResolver) {
  const samples::SampleProblem problem = samples::prrProblem();
  for (Method method :
       {Method::TaskPriority, Method::SingularityRobustPriority, Method::WeightedLeastNorm,
        Method::SelectivelyDamped, Method::SaturationInNullSpace}) {
    const MethodInfo& info = methodInfo(method);
    SCOPED_TRACE(info.key);
    EXPECT_EQ(methodFromKey(info.key), method);
    EXPECT_NE(std::string(info.reference), "");
    VelocityResolver resolver(beyondSettings(method));
    resolver.beginStep(problem.arm, problem.q, 0.0);
    const TaskBlock extra = checks::orientationTask();
    const Resolution r = resolver.resolve(problem.jacobian, problem.taskRate, extra);
    ASSERT_TRUE(r.ok()) << r.message;
    // At this regular posture and slow task every method meets the main task.
    EXPECT_TRUE(samples::matricesNear(problem.jacobian * r.jointRates, problem.taskRate, 1e-12));
    const std::vector<LabelledMatrix> matrices =
        methodMatrices(resolver.settings(), r, problem.jacobian, extra);
    EXPECT_NE(matrixByKey(matrices, "qdot"), nullptr);
    if (info.usesTasks) {
      EXPECT_EQ(r.extraError.size(), 1);
    }
  }
}

TEST(BeyondResolver, TheMatrixInspectorShowsEachMethodsOwnMatrices) {
  const samples::SampleProblem problem = samples::prrProblem();
  const TaskBlock extra = checks::orientationTask();
  const std::pair<Method, std::vector<const char*>> expected[] = {
      {Method::TaskPriority,
       {"pseudo_inverse", "projector", "projected_task", "projected_inverse"}},
      {Method::SingularityRobustPriority, {"pseudo_inverse", "projector", "secondary_inverse"}},
      {Method::WeightedLeastNorm, {"W", "limit_gradient", "weighted_inverse"}},
      {Method::SelectivelyDamped, {"direction_bounds"}},
      {Method::SaturationInNullSpace,
       {"W", "rate_lower", "rate_upper", "weighted_inverse", "task_scale"}},
  };
  for (const auto& [method, keys] : expected) {
    SCOPED_TRACE(methodInfo(method).key);
    VelocityResolver resolver(beyondSettings(method));
    resolver.beginStep(problem.arm, problem.q, 0.0);
    const Resolution r = resolver.resolve(problem.jacobian, problem.taskRate, extra);
    const std::vector<LabelledMatrix> matrices =
        methodMatrices(resolver.settings(), r, problem.jacobian, extra);
    for (const char* key : keys) {
      const LabelledMatrix* matrix = matrixByKey(matrices, key);
      ASSERT_NE(matrix, nullptr) << key;
      EXPECT_GT(matrix->value.size(), 0) << key;
    }
  }
  // priority: the inverse shown is the one applied, (J_c P)^+ J_c P = I on its row space.
  VelocityResolver resolver(beyondSettings(Method::TaskPriority));
  const Resolution r = resolver.resolve(problem.jacobian, problem.taskRate, extra);
  EXPECT_NEAR((r.projectedTask * r.projectedInverse)(0, 0), 1.0, 1e-12);
}

TEST(BeyondResolver, RefusesBadSettings) {
  ResolverSettings settings = beyondSettings(Method::SaturationInNullSpace);
  settings.rateBounds = Eigen::Vector3d(1.0, 0.0, 1.0);
  EXPECT_THROW(VelocityResolver{settings}, std::invalid_argument);
  settings = beyondSettings(Method::SelectivelyDamped);
  settings.gammaMax = -1.0;
  EXPECT_THROW(VelocityResolver{settings}, std::invalid_argument);
  settings = beyondSettings(Method::TaskPriority);
  settings.priorityLambda = std::nan("");
  EXPECT_THROW(VelocityResolver{settings}, std::invalid_argument);
  settings = beyondSettings(Method::SaturationInNullSpace);
  settings.rateBounds = Eigen::Vector2d(1.0, 1.0);
  VelocityResolver resolver(settings);
  EXPECT_THROW(resolver.beginStep(prrArm(), samples::posture(0, 0, 0), 0.1), std::invalid_argument);
}

RedundancyProblem limitedPrrProblem(Method method) {
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.model.joints[0].limits = JointLimits{-0.2, 0.6, 0.0};
  problem.model.joints[2].limits = JointLimits{-2.0, 1.5, 0.0};
  problem.settings.method = method;
  return problem;
}

TEST(BeyondResolver, AnSnsRunKeepsEveryRateAndPositionInsideItsBounds) {
  for (Integrator integrator : {Integrator::Euler, Integrator::RungeKutta4}) {
    RedundancyProblem problem = limitedPrrProblem(Method::SaturationInNullSpace);
    problem.settings.rateBounds = Eigen::Vector3d(0.08, 0.3, 0.3);
    TrajectoryPlan plan;
    plan.initialPosture = samples::posture(0.25, kPi / 12, kPi / 3);
    plan.target = Eigen::Vector2d(1.1, 0.3);
    plan.period = 4.0;
    plan.intervals = 200;
    plan.integrator = integrator;
    const TrajectoryResult result = runTrajectory(problem, plan, Environment{});
    ASSERT_FALSE(result.failed) << result.message;
    const TrajectoryHistory& h = result.history;
    for (int k = 0; k < h.steps(); ++k) {
      for (int i = 0; i < 3; ++i)
        ASSERT_LE(std::abs(h.jointRates()(i, k)), problem.settings.rateBounds[i] + 1e-9)
            << "step " << k << " joint " << i + 1;
      if (integrator == Integrator::Euler) {
        // The box keeps the Euler step inside the position limits.
        ASSERT_LE(h.q()(0, k), 0.6 + 1e-9);
        ASSERT_LE(h.q()(2, k), 1.5 + 1e-9);
      }
    }
  }
}

TEST(BeyondResolver, AWlnRunKeepsClearOfTheLimitsAndStopsNamingAJointStartedAtOne) {
  RedundancyProblem problem = limitedPrrProblem(Method::WeightedLeastNorm);
  TrajectoryPlan plan;
  plan.initialPosture = samples::posture(0.25, kPi / 12, kPi / 3);
  plan.target = Eigen::Vector2d(1.0, 0.2);
  plan.period = 4.0;
  plan.intervals = 400;
  plan.integrator = Integrator::RungeKutta4;
  const TrajectoryResult result = runTrajectory(problem, plan, Environment{});
  ASSERT_FALSE(result.failed) << result.message;
  for (int k = 0; k < result.history.steps(); ++k) {
    ASSERT_LT(result.history.q()(0, k), 0.6);
    ASSERT_GT(result.history.q()(0, k), -0.2);
  }
  plan.initialPosture[2] = 1.5;  // joint 3 at its upper limit
  const TrajectoryResult atLimit = runTrajectory(problem, plan, Environment{});
  EXPECT_TRUE(atLimit.failed);
  EXPECT_NE(atLimit.message.find("joint 3"), std::string::npos) << atLimit.message;
}

}  // namespace
}  // namespace redlab
