// The scenes of Problems 2.2-2.5 say what the problems say (posture, x-dot, omega, the method
// and the weights' ratios), and their answers satisfy the equations of the method they read the
// problem as, written out here independently of the solvers.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/lesson/exercise_check.h"
#include "redlab/math_constants.h"

namespace redlab {
namespace {

struct Scene {
  Scenario scenario;
  Eigen::VectorXd rates;
  Eigen::MatrixXd J;
};

Scene problemScene(const std::string& id) {
  const std::optional<ExerciseEntry> entry = findExercise(id);
  if (!entry)
    throw std::runtime_error("no exercise " + id);
  Scene scene{loadScenarioFile(entry->scenarioPath), {}, {}};
  const LessonExercise& exercise =
      *scene.scenario.lesson->steps[static_cast<std::size_t>(entry->step)].exercise;
  EXPECT_EQ(exercise.answer, AnswerKind::JointRates);
  scene.rates = exerciseAnswer(scene.scenario, exercise).value.col(0);
  scene.J = endEffectorJacobian(scene.scenario.problem.model, scene.scenario.plan.initialPosture,
                                scene.scenario.problem.space);
  return scene;
}

void expectBookSetting(const Scenario& scenario, const Eigen::Vector3d& posture) {
  EXPECT_EQ(scenario.problem.model.name, "RRP");
  EXPECT_TRUE(scenario.plan.initialPosture.isApprox(posture, 1e-12))
      << scenario.plan.initialPosture.transpose();
  ASSERT_TRUE(scenario.velocity.has_value());
  EXPECT_TRUE(scenario.velocity->taskRate.isApprox(Eigen::Vector2d(0.5, 0.0)));
  // l1 = 1.0 m, l2 = l3 = 0.5 m (Problem 2.2).
  ASSERT_EQ(scenario.problem.model.dof(), 3);
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[0].length, 1.0);
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[1].length, 0.5);
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[2].length, 0.5);
}

TEST(ProblemScenes, Problem2_2IsTheLeastNormExactSolution) {
  const std::pair<const char*, Eigen::Vector3d> cases[] = {
      {"problem-2.2a", {kPi / 12, kPi / 3, 0.25}}, {"problem-2.2b", {kPi / 2, 0.0, 0.25}}};
  for (const auto& [id, posture] : cases) {
    SCOPED_TRACE(id);
    const Scene scene = problemScene(id);
    expectBookSetting(scene.scenario, posture);
    // Exact, and with no part in the null space of J_e (Eq. 2.15-2.20).
    EXPECT_LT((scene.J * scene.rates - Eigen::Vector2d(0.5, 0.0)).norm(), 1e-9);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(scene.J);
    EXPECT_LT((lu.kernel().transpose() * scene.rates).norm(), 1e-9);
  }
}

TEST(ProblemScenes, Problem2_3MeetsBothTasksExactly) {
  const Scene scene = problemScene("problem-2.3");
  expectBookSetting(scene.scenario, {kPi / 6, kPi / 12, 0.25});
  EXPECT_LT((scene.J * scene.rates - Eigen::Vector2d(0.5, 0.0)).norm(), 1e-9);
  // The end-effector turns with the revolute joints only: phi-dot = q1-dot + q2-dot.
  EXPECT_NEAR(scene.rates[0] + scene.rates[1], kPi / 12, 1e-9);
}

TEST(ProblemScenes, Problem2_4IsDampedLeastSquaresWithLambdaPointOne) {
  const std::pair<const char*, Eigen::Vector3d> cases[] = {
      {"problem-2.4a", {kPi / 12, kPi / 3, 0.25}}, {"problem-2.4b", {kPi / 2, 0.0, 0.25}}};
  for (const auto& [id, posture] : cases) {
    SCOPED_TRACE(id);
    const Scene scene = problemScene(id);
    expectBookSetting(scene.scenario, posture);
    // Eq. 2.47 with lambda = 0.1.
    const Eigen::Matrix2d damped =
        scene.J * scene.J.transpose() + 0.01 * Eigen::Matrix2d::Identity();
    const Eigen::VectorXd expected =
        scene.J.transpose() * damped.inverse() * Eigen::Vector2d(0.5, 0.0);
    EXPECT_LT((scene.rates - expected).norm(), 1e-9);
  }
}

TEST(ProblemScenes, Problem2_5WeighsTheMainTaskThreeAndThirtyTimes) {
  const std::pair<const char*, Eigen::Vector3d> cases[] = {
      {"problem-2.5a", {kPi / 3, kPi / 12, 0.25}}, {"problem-2.5b", {kPi / 2, 0.0, 0.0}}};
  for (const auto& [id, posture] : cases) {
    SCOPED_TRACE(id);
    const Scene scene = problemScene(id);
    expectBookSetting(scene.scenario, posture);
    // Eq. 2.59 with W_e = I, W_c = 1/3, W_v = I/30 (the problem's ratios), J_c = [1, 1, 0] and
    // omega = pi/12: a common scale of the weights cancels.
    const Eigen::RowVector3d Jc(1.0, 1.0, 0.0);
    const Eigen::Matrix3d normal = scene.J.transpose() * scene.J + Jc.transpose() * Jc / 3.0 +
                                   Eigen::Matrix3d::Identity() / 30.0;
    const Eigen::Vector3d right =
        scene.J.transpose() * Eigen::Vector2d(0.5, 0.0) + Jc.transpose() * (kPi / 12) / 3.0;
    EXPECT_LT((scene.rates - normal.inverse() * right).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace redlab
