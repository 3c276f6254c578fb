// The shipped scenario files: listed, named after themselves, found by name or path, and the
// velocity exercises give the book's joint rates.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::kPrinted;  // "to 4 decimals"
using samples::shipped;

const std::vector<std::string>& kShipped = samples::kShippedScenarios;

TEST(ScenarioFiles, EveryShippedFileIsListedNamedAfterItselfAndDescribed) {
  const std::vector<std::string> files = listScenarioFiles();
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const std::string path = findScenario(name);
    EXPECT_NE(std::find(files.begin(), files.end(), path), files.end());
    const Scenario scenario = loadScenarioFile(path);
    EXPECT_EQ(scenario.name, name);
    EXPECT_FALSE(scenario.title.empty());
    EXPECT_GT(scenario.description.size(), 100u);
    // A shipped scene loads silently: a lecturer should never see a warning for our own file
    // (Problem 2.6's printed negative buffer is stored as its width, erratum T11).
    for (const std::string& warning : scenario.warnings)
      ADD_FAILURE() << warning;
  }
}

// The velocity-level files resolve, through the same path the app uses (resolveRates with the
// file's method and tasks), to the joint rates the book prints.
TEST(ScenarioFiles, VelocityExercisesGiveTheBooksJointRates) {
  struct Case {
    const char* name;
    std::vector<double> printed;
    const char* equation;
  };
  const Case cases[] = {
      {"example-2.2a", {0.4466, 0.0319, -0.1511}, "2.25"},
      {"example-2.3", {0.6174, -0.0701, 0.3319}, "2.42 (erratum E4)"},
      {"example-2.4a", {0.4379, 0.0239, -0.1498}, "2.50"},
      {"example-2.4b", {0.2212, -0.2212, -0.1106}, "2.53"},
      {"example-2.5a", {0.5764, -0.0283, 0.2338}, "2.61"},
      {"example-2.5b", {0.5669, -0.0373, 0.2461}, "2.64"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.name) + ", Eq. " + c.equation);
    const Scenario scenario = shipped(c.name);
    ASSERT_TRUE(scenario.velocity.has_value());
    VelocityResolver resolver(scenario.problem.settings);
    RateStep step;
    resolveRates(scenario.problem, scenario.obstacles, resolver, scenario.plan.initialPosture,
                 scenario.velocity->taskRate, step);
    ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(step.resolution.jointRates[i], c.printed[i], 5e-5 + 1e-12) << "entry " << i;
  }
  // Example 2.2 (b): the row-rank inverse fails at the singular posture; the SVD pseudo-inverse
  // gives Eq. 2.32.
  Scenario singular = shipped("example-2.2b");
  VelocityResolver rowRank(singular.problem.settings);
  RateStep step;
  resolveRates(singular.problem, singular.obstacles, rowRank, singular.plan.initialPosture,
               singular.velocity->taskRate, step);
  EXPECT_FALSE(step.resolution.ok());
  singular.problem.settings.method = Method::PseudoInverse;
  VelocityResolver pinv(singular.problem.settings);
  resolveRates(singular.problem, singular.obstacles, pinv, singular.plan.initialPosture,
               singular.velocity->taskRate, step);
  ASSERT_TRUE(step.resolution.ok());
  const double printed[] = {0.2222, -0.2222, -0.1111};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(step.resolution.jointRates[i], printed[i], 5e-5 + 1e-12);
}

TEST(ScenarioFiles, FindScenarioAcceptsNamesFileNamesAndPaths) {
  const std::string path = findScenario("example-2.6");
  EXPECT_EQ(std::filesystem::path(path).filename(), "example-2.6.json");
  EXPECT_EQ(findScenario("example-2.6.json"), path);
  EXPECT_EQ(findScenario(path), path);
  try {
    findScenario("no-such-example");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("no-such-example"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("REDLAB_SCENARIOS"), std::string::npos);
  }
}

TEST(ScenarioFiles, EnvironmentVariableReplacesTheSearchPath) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "redlab-scenario-test-search";
  std::filesystem::create_directories(dir);
  {
    std::ofstream out(dir / "example-2.6.json");
    out << toJson(shipped("example-2.6"));
  }
  ::setenv("REDLAB_SCENARIOS", dir.c_str(), 1);
  const std::vector<std::string> paths = scenarioSearchPaths();
  const std::string found = findScenario("example-2.6");
  const std::vector<std::string> files = listScenarioFiles();
  bool missing = false;
  try {
    findScenario("example-2.7");
  } catch (const ScenarioError&) {
    missing = true;
  }
  ::unsetenv("REDLAB_SCENARIOS");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0], dir.string());
  EXPECT_EQ(found, (dir / "example-2.6.json").string());
  EXPECT_EQ(files.size(), 1u);
  EXPECT_TRUE(missing);
}

TEST(ScenarioFiles, UnreadableFileNamesThePath) {
  try {
    loadScenarioFile("/nonexistent/scenario.json");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.source(), "/nonexistent/scenario.json");
    EXPECT_NE(std::string(error.what()).find("/nonexistent/scenario.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace redlab
