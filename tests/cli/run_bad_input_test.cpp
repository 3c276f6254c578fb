// `run` with input it cannot use: each case exits with 2, prints nothing on stdout and one
// stderr line that says which file (and field, and line where known) or flag is wrong.

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

void expectBadInput(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  const CliRun run = runCliArgs(args);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
  EXPECT_EQ(run.err.rfind("redundancy-cli: ", 0), 0u) << run.err;
  for (const std::string& part : parts)
    EXPECT_NE(run.err.find(part), std::string::npos) << "missing '" << part << "' in " << run.err;
}

constexpr const char* kGoodScenario = R"({
  "version": 1, "name": "good", "arm": "PRR", "initial_posture": [0, 0.5, 0.5],
  "target": [1.25, 0.25], "method": {"name": "dls"}
})";

TEST(RunBadInput, SyntaxErrorGivesFileLineAndColumn) {
  const TempDirectory directory;
  const std::string file =
      directory.write("broken.json", "{\n  \"version\": 1,\n  \"name\": \"broken\",,\n}\n");
  expectBadInput({"run", file}, {file + ":3:", "invalid JSON"});
}

TEST(RunBadInput, UnknownFieldIsNamedWithAHint) {
  const TempDirectory directory;
  std::string text = kGoodScenario;
  text.replace(text.find("\"method\""), 8, "\"methd\"");
  const std::string file = directory.write("typo.json", text);
  expectBadInput({"run", file}, {file, "methd", "unknown field", "did you mean \"method\""});
}

TEST(RunBadInput, WrongValuesNameTheField) {
  const TempDirectory directory;
  std::string shortPosture = kGoodScenario;
  shortPosture.replace(shortPosture.find("[0, 0.5, 0.5]"), 13, "[0, 0.5]");
  expectBadInput({"run", directory.write("posture.json", shortPosture)}, {"initial_posture"});
  std::string noIntervals = kGoodScenario;
  noIntervals.replace(noIntervals.find("\"method\""), 0, "\"trajectory\": {\"intervals\": 0}, ");
  expectBadInput({"run", directory.write("intervals.json", noIntervals)}, {"trajectory.intervals"});
}

TEST(RunBadInput, MissingFileIsNamed) {
  const TempDirectory directory;
  const std::string file = directory.file("absent.json");
  expectBadInput({"run", file}, {file, "no such file"});
}

TEST(RunBadInput, AnEmptyScenarioOrArmIsCalledEmptyNotAMissingFile) {
  expectBadInput({"run", ""}, {"scenario: got an empty value", "'examples'"});
  expectBadInput({"rates", "--arm", "", "--q", "0,0,0", "--xdot", "0.5,0"},
                 {"--arm: got an empty value", "PRR, RRP"});
}

TEST(RunBadInput, UnknownNameListsWhereItLooked) {
  std::vector<std::string> parts = {"no-such-scenario", "no such scenario; looked in"};
  for (const std::string& directory : scenarioSearchPaths())
    parts.push_back(directory);
  expectBadInput({"run", "no-such-scenario"}, parts);
}

// REDLAB_SCENARIOS replaces the search path; the previous value is restored afterwards.
class ScenarioPathFromEnvironment : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* value = std::getenv("REDLAB_SCENARIOS"))
      saved_ = value;
    ::setenv("REDLAB_SCENARIOS", directory_.path().c_str(), 1);
  }
  void TearDown() override {
    if (saved_)
      ::setenv("REDLAB_SCENARIOS", saved_->c_str(), 1);
    else
      ::unsetenv("REDLAB_SCENARIOS");
  }
  TempDirectory directory_;
  std::optional<std::string> saved_;
};

TEST_F(ScenarioPathFromEnvironment, NamesAreLookedUpThereOnly) {
  expectBadInput({"run", "example-2.6"}, {"no such scenario; looked in " + directory_.path()});
  const CliRun empty = runCliLine("examples");
  EXPECT_EQ(empty.exitCode, 0);
  EXPECT_EQ(empty.out, "no scenario files in " + directory_.path() +
                           " (set REDLAB_SCENARIOS to search other directories)\n");

  directory_.write("mine.json", R"({"version": 1, "name": "mine", "arm": "PRR",
    "initial_posture": [0, 0.5, 0.5], "target": [1, 0.5], "method": {"name": "dls"}})");
  const CliRun listed = runCliLine("examples");
  EXPECT_EQ(listed.out, "mine  mine\n");  // no title: the name stands in
  EXPECT_EQ(runCliLine("run mine").exitCode, 0);
}

TEST(RunBadInput, UnwritableCsvPathIsNamed) {
  const TempDirectory directory;
  const std::string csv = directory.file("missing-directory/run.csv");
  expectBadInput({"run", "example-2.6", "--csv", csv}, {"--csv", csv});
}

TEST(RunBadInput, OverridesAreChecked) {
  expectBadInput({"run", "example-2.6", "--steps", "0"}, {"--steps", "from 1 to"});
  expectBadInput({"run", "example-2.6", "--integrator", "midpoint"},
                 {"--integrator", "midpoint", "euler or rk4"});
  expectBadInput({"run"}, {"scenario"});
}

}  // namespace
}  // namespace redlab::cli::testing
