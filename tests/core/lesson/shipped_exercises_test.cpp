// Every exercise of the shipped scenario files: the core's own answer, as a student would copy
// it with the book's 4 decimals, is right, and moving any one component by 1e-2 makes exactly
// that component wrong.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "redlab/lesson/exercise_check.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

// Problem 2.1 (b), derived by hand from the project's reading of the RRP arm (docs/methods.md):
// the answer's symbolic form cannot be printed from the core's numbers. Entries column-major.
const std::vector<std::string> kRrpJacobianEntries = {"-l1*sin(q1) - (l2 + l3 + q3)*sin(q1 + q2)",
                                                      "l1*cos(q1) + (l2 + l3 + q3)*cos(q1 + q2)",
                                                      "-(l2 + l3 + q3)*sin(q1 + q2)",
                                                      "(l2 + l3 + q3)*cos(q1 + q2)",
                                                      "cos(q1 + q2)",
                                                      "sin(q1 + q2)"};

std::string jacobianText(const std::vector<std::string>& entries) {
  return entries[0] + ", " + entries[2] + ", " + entries[4] + "; " + entries[1] + ", " +
         entries[3] + ", " + entries[5];
}

const LessonExercise& exerciseOf(const Scenario& scenario, const ExerciseEntry& entry) {
  return *scenario.lesson->steps.at(static_cast<std::size_t>(entry.step)).exercise;
}

TEST(ShippedExercises, IncludeTheNineOfProblems2_1To2_5) {
  std::set<std::string> ids;
  for (const ExerciseEntry& entry : listExercises())
    ids.insert(entry.id);
  for (const char* id :
       {"problem-2.1a", "problem-2.1b", "problem-2.2a", "problem-2.2b", "problem-2.3",
        "problem-2.4a", "problem-2.4b", "problem-2.5a", "problem-2.5b"})
    EXPECT_EQ(ids.count(id), 1u) << id;
  ASSERT_TRUE(findExercise("problem-2.2a").has_value());
  EXPECT_EQ(findExercise("problem-2.2a")->scenarioName, "problem-2.2a");
  EXPECT_FALSE(findExercise("problem-9.9").has_value());
}

TEST(ShippedExercises, TheCoresAnswerIsRightAndEachComponentOffByOneCentiIsWrong) {
  const std::vector<ExerciseEntry> entries = listExercises();
  ASSERT_FALSE(entries.empty());
  for (const ExerciseEntry& entry : entries) {
    SCOPED_TRACE(entry.id);
    const Scenario scenario = loadScenarioFile(entry.scenarioPath);
    const LessonExercise& exercise = exerciseOf(scenario, entry);
    const ExerciseAnswer answer = exerciseAnswer(scenario, exercise);
    const Eigen::Index count = answer.value.size();
    if (answer.kind == AnswerKind::Jacobian) {
      // The expected expressions are known for the RRP arm only.
      ASSERT_EQ(scenario.problem.model.name, "RRP") << "write this arm's J_e in the test";
      ASSERT_EQ(count, 6);
      EXPECT_TRUE(checkAnswer(scenario, exercise, jacobianText(kRrpJacobianEntries)).right);
      for (Eigen::Index i = 0; i < count; ++i) {
        std::vector<std::string> off = kRrpJacobianEntries;
        off[static_cast<std::size_t>(i)] += " + 0.01";
        const AnswerCheck check = checkAnswer(scenario, exercise, jacobianText(off));
        EXPECT_FALSE(check.right);
        ASSERT_EQ(check.components.size(), 6u);
        for (Eigen::Index k = 0; k < count; ++k)
          EXPECT_EQ(check.components[static_cast<std::size_t>(k)].right, k != i) << i << " " << k;
        EXPECT_NE(check.message.find(answer.labels[static_cast<std::size_t>(i)]), std::string::npos)
            << check.message;
      }
      continue;
    }
    const auto typed = [&](Eigen::Index changed, double by, int decimals) {
      std::string text;
      for (Eigen::Index i = 0; i < count; ++i)
        text +=
            (i ? ", " : "") + formatFixed(answer.value(i) + (i == changed ? by : 0.0), decimals);
      return text;
    };
    // A whole number is typed without decimals.
    const AnswerCheck right =
        checkAnswer(scenario, exercise, typed(-1, 0.0, answer.wholeNumber ? 0 : 4));
    EXPECT_TRUE(right.right) << right.message;
    for (Eigen::Index i = 0; i < count; ++i) {
      // Printed with the decimals that show the change, also for a whole number.
      const AnswerCheck check = checkAnswer(scenario, exercise, typed(i, 1e-2, 6));
      EXPECT_FALSE(check.right) << "component " << i;
      ASSERT_EQ(check.components.size(), static_cast<std::size_t>(count));
      for (Eigen::Index k = 0; k < count; ++k)
        EXPECT_EQ(check.components[static_cast<std::size_t>(k)].right, k != i) << i << " " << k;
      EXPECT_NE(check.message.find(answer.labels[static_cast<std::size_t>(i)]), std::string::npos)
          << check.message;
    }
  }
}

TEST(ShippedExercises, WorkedStepsEndInTheAnswer) {
  for (const ExerciseEntry& entry : listExercises()) {
    SCOPED_TRACE(entry.id);
    const Scenario scenario = loadScenarioFile(entry.scenarioPath);
    const LessonExercise& exercise = exerciseOf(scenario, entry);
    const std::vector<LabelledMatrix> steps = workedSteps(scenario, exercise);
    ASSERT_FALSE(steps.empty());
    const ExerciseAnswer answer = exerciseAnswer(scenario, exercise);
    if (answer.kind == AnswerKind::Jacobian || answer.kind == AnswerKind::JointRates ||
        answer.kind == AnswerKind::DegreeOfRedundancy)
      EXPECT_TRUE(steps.back().value.isApprox(answer.value)) << steps.back().key;
  }
}

}  // namespace
}  // namespace redlab
