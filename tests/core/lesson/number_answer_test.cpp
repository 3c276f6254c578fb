// Answers typed as numbers: joint rates, the degree of redundancy and a run's final posture,
// compared component by component within 1e-3 in each component's unit.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

#include "lesson_scenes.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/lesson/exercise_check.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

using lesson_test::exerciseOf;
using lesson_test::kProblem22aPosture;
using lesson_test::rrpVelocityScene;

std::string listText(const Eigen::VectorXd& v, int decimals = 4) {
  std::string text;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    text += (i ? ", " : "") + formatFixed(v[i], decimals);
  return text;
}

TEST(NumberAnswer, JointRatesSolveTheTaskAndAreCheckedPerComponent) {
  const Scenario scene = rrpVelocityScene(kProblem22aPosture);
  const LessonExercise exercise = exerciseOf(AnswerKind::JointRates);
  const ExerciseAnswer answer = exerciseAnswer(scene, exercise);
  ASSERT_EQ(answer.value.size(), 3);
  // The pseudo-inverse's rates reproduce x-dot exactly at this regular posture.
  const Eigen::MatrixXd J =
      endEffectorJacobian(scene.problem.model, scene.plan.initialPosture, scene.problem.space);
  EXPECT_LT((J * answer.value - scene.velocity->taskRate).norm(), 1e-9);
  EXPECT_EQ(answer.units, (std::vector<std::string>{"rad/s", "rad/s", "m/s"}));

  const Eigen::VectorXd rates = answer.value.col(0);
  EXPECT_TRUE(checkAnswer(scene, exercise, listText(rates)).right);
  // Typed as a column, too.
  std::string column;
  for (Eigen::Index i = 0; i < 3; ++i)
    column += (i ? "; " : "") + formatFixed(rates[i]);
  EXPECT_TRUE(checkAnswer(scene, exercise, column).right);
  for (Eigen::Index i = 0; i < 3; ++i) {
    Eigen::VectorXd off = rates;
    off[i] += 1e-2;
    const AnswerCheck check = checkAnswer(scene, exercise, listText(off, 6));
    EXPECT_FALSE(check.right);
    ASSERT_EQ(check.components.size(), 3u);
    for (Eigen::Index k = 0; k < 3; ++k)
      EXPECT_EQ(check.components[static_cast<std::size_t>(k)].right, k != i) << k;
    const std::string label = "dq" + std::to_string(i + 1) + "/dt";
    EXPECT_EQ(check.components[static_cast<std::size_t>(i)].label, label);
    EXPECT_NE(check.message.find(label), std::string::npos) << check.message;
    EXPECT_NE(check.message.find(i == 2 ? "m/s" : "rad/s"), std::string::npos) << check.message;
  }
}

TEST(NumberAnswer, TheBooksRatesOfExample2_2aAreRight) {
  // Eq. 2.25 prints q-dot = (0.4466, 0.0319, -0.1511) for the PRR arm at (0.25, pi/12, pi/3).
  const Scenario scene = parseScenario(
      R"({"version": 1, "name": "prr", "title": "t", "description": "d", "arm": "PRR",
          "task_space": "position", "initial_posture": [0.25, 0.2617993877991494, 1.0471975511965976],
          "target": [1, 0.5], "velocity": {"task_rate": [0.5, 0]}, "method": {"name": "pinv"}})",
      "<prr>");
  const LessonExercise exercise = exerciseOf(AnswerKind::JointRates);
  EXPECT_TRUE(checkAnswer(scene, exercise, "0.4466, 0.0319, -0.1511").right);
  EXPECT_FALSE(checkAnswer(scene, exercise, "0.4466, 0.0319, 0.1511").right);
}

TEST(NumberAnswer, BadInputsAreNamed) {
  const Scenario scene = rrpVelocityScene(kProblem22aPosture);
  const LessonExercise exercise = exerciseOf(AnswerKind::JointRates);
  const AnswerCheck few = checkAnswer(scene, exercise, "0.1, 0.2");
  EXPECT_EQ(few.inputProblem, "3 numbers expected, got 2");
  EXPECT_FALSE(few.right);
  EXPECT_TRUE(few.components.empty());
  EXPECT_EQ(few.message, few.inputProblem);
  EXPECT_NE(checkAnswer(scene, exercise, "0.1, x, 0.3").inputProblem.find("item 2"),
            std::string::npos);
  EXPECT_NE(checkAnswer(scene, exercise, "").inputProblem.find("the answer is empty"),
            std::string::npos);
  EXPECT_NE(checkAnswer(scene, exercise, "0.1, 0.2; 0.3").inputProblem.find("row 2"),
            std::string::npos);
}

TEST(NumberAnswer, TheDegreeOfRedundancyIsAWholeNumberComparedExactly) {
  const Scenario scene = rrpVelocityScene(kProblem22aPosture);
  const LessonExercise exercise = exerciseOf(AnswerKind::DegreeOfRedundancy);
  // Three joints, two task coordinates (Sec. 2.1.1).
  const AnswerCheck right = checkAnswer(scene, exercise, "1");
  EXPECT_TRUE(right.right) << right.message;
  ASSERT_EQ(right.components.size(), 1u);
  EXPECT_EQ(right.components[0].tolerance, 0.0);
  EXPECT_FALSE(checkAnswer(scene, exercise, "1.0005").right);
  const AnswerCheck wrong = checkAnswer(scene, exercise, "2");
  EXPECT_FALSE(wrong.right);
  EXPECT_NE(wrong.message.find("r:"), std::string::npos) << wrong.message;
  EXPECT_EQ(checkAnswer(scene, exercise, "1, 0").inputProblem, "1 numbers expected, got 2");
}

TEST(NumberAnswer, ARunsFinalPostureReachesTheTarget) {
  const Scenario scene = parseScenario(
      R"({"version": 1, "name": "rrp-run", "title": "t", "description": "d", "arm": "RRP",
          "task_space": "position", "initial_posture": [0.2617993877991494, 1.0471975511965976, 0.25],
          "target": [1.2, 1.0], "trajectory": {"period": 5, "intervals": 200},
          "method": {"name": "dls", "lambda": 0.05}})",
      "<rrp-run>");
  const LessonExercise posture = exerciseOf(AnswerKind::FinalPosture);
  const ExerciseAnswer answer = exerciseAnswer(scene, posture);
  const Eigen::VectorXd qT = answer.value.col(0);
  const Eigen::VectorXd x = forwardKinematics(scene.problem.model, qT, scene.problem.space);
  EXPECT_LT((x - Eigen::Vector2d(1.2, 1.0)).norm(), 1e-3);
  EXPECT_EQ(answer.units, (std::vector<std::string>{"rad", "rad", "m"}));
  EXPECT_TRUE(checkAnswer(scene, posture, listText(qT)).right);

  const LessonExercise position = exerciseOf(AnswerKind::FinalPosition);
  EXPECT_TRUE(checkAnswer(scene, position, "1.2, 1.0").right);
  EXPECT_FALSE(checkAnswer(scene, position, "1.2, 1.01").right);
  // A run has no velocity section to resolve.
  EXPECT_THROW(exerciseAnswer(scene, exerciseOf(AnswerKind::JointRates)), std::invalid_argument);
}

TEST(NumberAnswer, JointRatesUseTheMethodOfTheStepThatAsks) {
  // The file resolves with pinv; the exercise's step shows damped least squares, lambda = 0.5.
  const Scenario scene = parseScenario(
      R"({"version": 2, "name": "rrp-step", "title": "t", "description": "d", "arm": "RRP",
          "task_space": "position", "initial_posture": [0.2617993877991494, 1.0471975511965976, 0.25],
          "target": [1, 1], "velocity": {"task_rate": [0.5, 0]}, "method": {"name": "pinv"},
          "lesson": {"steps": [{"title": "a", "text": "b",
            "state": {"method": {"name": "dls", "lambda": 0.5}},
            "exercise": {"id": "step-method", "question": "q", "answer": "joint_rates"}}]}})",
      "<rrp-step>");
  const LessonExercise& exercise = *scene.lesson->steps[0].exercise;
  const Eigen::VectorXd rates = exerciseAnswer(scene, exercise).value.col(0);
  const Eigen::MatrixXd J =
      endEffectorJacobian(scene.problem.model, scene.plan.initialPosture, scene.problem.space);
  // Eq. 2.47 with lambda = 0.5.
  const Eigen::Matrix2d damped = J * J.transpose() + 0.25 * Eigen::Matrix2d::Identity();
  const Eigen::VectorXd expected = J.transpose() * damped.inverse() * Eigen::Vector2d(0.5, 0.0);
  EXPECT_LT((rates - expected).norm(), 1e-9);
  EXPECT_GT((J * rates - Eigen::Vector2d(0.5, 0.0)).norm(), 1e-2) << "damped, not exact";
  const std::vector<LabelledMatrix> steps = workedSteps(scene, exercise);
  ASSERT_FALSE(steps.empty());
  EXPECT_TRUE(steps.back().value.isApprox(rates));
  EXPECT_NE(matrixByKey(steps, "damped_inverse"), nullptr);
}

TEST(WorkedSteps, EndInTheAnswer) {
  const Scenario scene = rrpVelocityScene(kProblem22aPosture);
  const LessonExercise rates = exerciseOf(AnswerKind::JointRates);
  const std::vector<LabelledMatrix> steps = workedSteps(scene, rates);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.back().key, "qdot");
  EXPECT_TRUE(steps.back().value.isApprox(exerciseAnswer(scene, rates).value));
  bool hasJacobian = false;
  bool hasPseudoInverse = false;
  for (const LabelledMatrix& step : steps) {
    hasJacobian = hasJacobian || step.key == "J_e";
    hasPseudoInverse = hasPseudoInverse || step.key == "pseudo_inverse";
  }
  EXPECT_TRUE(hasJacobian);
  EXPECT_TRUE(hasPseudoInverse);

  const std::vector<LabelledMatrix> redundancy =
      workedSteps(scene, exerciseOf(AnswerKind::DegreeOfRedundancy));
  ASSERT_FALSE(redundancy.empty());
  EXPECT_EQ(redundancy.back().key, "r");
  EXPECT_EQ(redundancy.back().value(0, 0), 1.0);
}

}  // namespace
}  // namespace redlab
