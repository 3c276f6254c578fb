// `exercises` lists the lessons' exercises and `check` judges a typed answer: exit 0 right,
// 4 wrong, 2 for an unknown exercise or an answer that cannot be read.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/lesson/exercise_check.h"
#include "redlab/text/number_format.h"

namespace redlab::cli::testing {
namespace {

const std::vector<std::string> kIds = {"problem-2.1a", "problem-2.1b", "problem-2.2a",
                                       "problem-2.2b", "problem-2.3",  "problem-2.4a",
                                       "problem-2.4b", "problem-2.5a", "problem-2.5b"};

// The core's answer to `id` as a student would type it, with 4 decimals; `changed` moved by
// `by`.
std::string typedAnswer(const std::string& id, int changed = -1, double by = 0.0) {
  const ExerciseEntry entry = *findExercise(id);
  const Scenario scenario = loadScenarioFile(entry.scenarioPath);
  const ExerciseAnswer answer = exerciseAnswer(
      scenario, *scenario.lesson->steps[static_cast<std::size_t>(entry.step)].exercise);
  std::string text;
  for (Eigen::Index i = 0; i < answer.value.size(); ++i)
    text += (i ? ", " : "") + formatFixed(answer.value(i) + (i == changed ? by : 0.0), 6);
  return text;
}

// Other lessons may ship exercises too; the nine of Problems 2.1-2.5 are among them.
TEST(ExercisesCommand, ListsTheExercisesOfProblems2_1To2_5WithSceneAndQuestion) {
  const CliRun run = runCliLine("exercises");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const std::string& id : kIds)
    EXPECT_NE(run.out.find(id + "  "), std::string::npos) << id;
  const std::size_t line = run.out.find("problem-2.1b ");
  ASSERT_NE(line, std::string::npos);
  const std::string text = run.out.substr(line, run.out.find('\n', line) - line);
  EXPECT_NE(text.find(" problem-2.1 "), std::string::npos) << text;
  EXPECT_NE(text.find("Type J_e as expressions"), std::string::npos) << text;
  EXPECT_EQ(lineCount(run.out), static_cast<int>(listExercises().size()));

  const CliRun json = runCliLine("exercises --json");
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const nlohmann::json list = nlohmann::json::parse(json.out);
  ASSERT_EQ(list.size(), listExercises().size());
  std::vector<std::string> ids;
  for (const nlohmann::json& item : list) {
    ids.push_back(item["id"].get<std::string>());
    EXPECT_FALSE(item["question"].get<std::string>().empty());
    EXPECT_TRUE(item.contains("scene"));
    if (item["id"] == "problem-2.1a")
      EXPECT_EQ(item["answer"], "degree_of_redundancy");
    if (item["id"] == "problem-2.1b")
      EXPECT_EQ(item["answer"], "jacobian");
  }
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  for (const std::string& id : kIds)
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
}

TEST(CheckCommand, TheCoresAnswerIsRightWithItsTolerance) {
  const CliRun run = runCliArgs({"check", "problem-2.2a", "--answer", typedAnswer("problem-2.2a")});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.out.rfind("problem-2.2a: right\n", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("dq3/dt  right  (within 0.001 m/s)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("dq1/dt  right  (within 0.001 rad/s)"), std::string::npos) << run.out;
}

TEST(CheckCommand, AWrongComponentExitsFourAndIsNamed) {
  const CliRun run =
      runCliArgs({"check", "problem-2.4b", "--answer", typedAnswer("problem-2.4b", 1, 0.01)});
  EXPECT_EQ(run.exitCode, 4) << run.err;
  EXPECT_NE(run.out.find("problem-2.4b: wrong"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("dq2/dt  wrong"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("dq1/dt  right"), std::string::npos) << run.out;
}

TEST(CheckCommand, TheDegreeOfRedundancyAndTheJacobian) {
  EXPECT_EQ(runCliLine("check problem-2.1a --answer 1").exitCode, 0);
  const CliRun wrong = runCliLine("check problem-2.1a --answer 2");
  EXPECT_EQ(wrong.exitCode, 4);
  EXPECT_NE(wrong.out.find("r  wrong  (exact)"), std::string::npos) << wrong.out;
  const std::string jacobian =
      "-l1*sin(q1) - (l2 + l3 + q3)*sin(q1 + q2), -(l2 + l3 + q3)*sin(q1 + q2), cos(q1 + q2); "
      "l1*cos(q1) + (l2 + l3 + q3)*cos(q1 + q2), (l2 + l3 + q3)*cos(q1 + q2), sin(q1 + q2)";
  const CliRun right = runCliArgs({"check", "problem-2.1b", "--answer", jacobian});
  EXPECT_EQ(right.exitCode, 0) << right.err << right.out;
  const CliRun unknown = runCliArgs({"check", "problem-2.1b", "--answer", jacobian + " + q4"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("--answer: unknown variable q4"), std::string::npos) << unknown.err;
}

TEST(CheckCommand, BadInputExitsTwoAndNamesTheProblem) {
  const CliRun unknown = runCliLine("check problem-9.9 --answer 1");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("no exercise 'problem-9.9'"), std::string::npos) << unknown.err;
  const CliRun few = runCliLine("check problem-2.2a --answer 0.1,0.2");
  EXPECT_EQ(few.exitCode, 2);
  EXPECT_NE(few.err.find("--answer: 3 numbers expected, got 2"), std::string::npos) << few.err;
  const CliRun word = runCliLine("check problem-2.2a --answer 0.1,abc,0.2");
  EXPECT_EQ(word.exitCode, 2);
  EXPECT_NE(word.err.find("item 2 'abc'"), std::string::npos) << word.err;
  EXPECT_EQ(runCliLine("check problem-2.2a").exitCode, 2);
  EXPECT_TRUE(runCliLine("check problem-2.2a").out.empty());
}

TEST(CheckCommand, ANegativeFirstNumberIsAnAnswerNotAFlag) {
  const CliRun run = runCliArgs({"check", "problem-2.2a", "--answer", "-0.1, 0.2, 0.3"});
  EXPECT_NE(run.exitCode, 2) << run.err;
}

TEST(CheckCommand, JsonHasTheDocumentedKeysAndStepsOnlyWhenAsked) {
  const CliRun run = runCliArgs(
      {"check", "problem-2.3", "--answer", typedAnswer("problem-2.3", 2, -0.01), "--json"});
  EXPECT_EQ(run.exitCode, 4) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["id"], "problem-2.3");
  EXPECT_EQ(report["right"], false);
  ASSERT_EQ(report["components"].size(), 3u);
  EXPECT_EQ(report["components"][2]["index"], 2);
  EXPECT_EQ(report["components"][2]["right"], false);
  EXPECT_EQ(report["components"][0]["right"], true);
  EXPECT_DOUBLE_EQ(report["components"][0]["tolerance"].get<double>(), 1e-3);
  EXPECT_NE(report["message"].get<std::string>().find("dq3/dt"), std::string::npos);
  EXPECT_FALSE(report.contains("steps"));
  EXPECT_FALSE(report.contains("answer"));

  const CliRun steps = runCliArgs(
      {"check", "problem-2.3", "--answer", typedAnswer("problem-2.3"), "--json", "--steps"});
  EXPECT_EQ(steps.exitCode, 0) << steps.err;
  const nlohmann::json worked = nlohmann::json::parse(steps.out);
  EXPECT_TRUE(worked["steps"].contains("J_a"));
  EXPECT_TRUE(worked["steps"].contains("qdot"));
  ASSERT_EQ(worked["answer"].size(), 3u);
}

TEST(CheckCommand, StepsPrintTheMatricesAndEndInTheAnswer) {
  const CliRun run =
      runCliArgs({"check", "problem-2.4a", "--answer", typedAnswer("problem-2.4a"), "--steps"});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("Worked steps:\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("J_e =\n"), std::string::npos) << run.out;
  const std::size_t answer = run.out.find("answer: ");
  ASSERT_NE(answer, std::string::npos);
  EXPECT_EQ(run.out.find('\n', answer), run.out.size() - 1) << "the answer is the last line";
}

}  // namespace
}  // namespace redlab::cli::testing
