// `examples` lists every shipped scenario by the name `run` accepts, and `rates --arm` takes
// the arm (and the default posture) from a scenario.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

const std::vector<std::string>& kShipped = samples::kShippedScenarios;

TEST(ExamplesCommand, ListsEveryShippedScenarioWithItsTitle) {
  const CliRun run = runCliLine("examples");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(lineCount(run.out), static_cast<int>(kShipped.size())) << run.out;
  for (const std::string& name : kShipped) {
    const Scenario scenario = loadScenarioFile(findScenario(name));
    EXPECT_NE(run.out.find(name + "  "), std::string::npos) << name;
    EXPECT_NE(run.out.find(scenario.title), std::string::npos) << scenario.title;
  }
}

TEST(ExamplesCommand, JsonNamesRunAccepts) {
  const CliRun run = runCliLine("examples --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json list = nlohmann::json::parse(run.out);
  ASSERT_EQ(list.size(), kShipped.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(list[i]["name"], kShipped[i]);
    EXPECT_EQ(list[i]["file"], findScenario(kShipped[i]));
    EXPECT_FALSE(list[i]["title"].get<std::string>().empty());
    EXPECT_FALSE(list[i].contains("error"));
    // Every listed name runs; a scenario may be built to show its method failing (exit 3),
    // and then its report says so.
    const CliRun ran = runCliArgs({"run", list[i]["name"].get<std::string>(), "--json"});
    ASSERT_TRUE(ran.exitCode == 0 || ran.exitCode == 3) << list[i]["name"] << "\n" << ran.err;
    // A compare file reports every run, the scene's first (an array); exit 3 means some failed.
    const nlohmann::json report = nlohmann::json::parse(ran.out);
    bool anyFailed = false;
    for (const nlohmann::json& one : report.is_array() ? report : nlohmann::json::array({report}))
      anyFailed = anyFailed || one.value("failed", false);
    EXPECT_EQ(anyFailed, ran.exitCode == 3) << list[i]["name"];
  }
}

TEST(RatesWithScenarioArm, TakesTheArmAndTheInitialPosture) {
  const CliRun run = runCliLine("rates --arm example-2.9 --xdot 0.5,0 --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["problem"]["arm"], "PRR");
  EXPECT_EQ(report["problem"]["q"], nlohmann::json({0.0, 0.5, 0.5}));

  // --q still wins, and gives the same answer as the preset arm at that posture.
  const std::string rates = " --q 0.25,pi/12,pi/3 --xdot 0.5,0 --method pinv --json";
  const nlohmann::json fromScenario =
      nlohmann::json::parse(runCliLine("rates --arm example-2.6" + rates).out);
  const nlohmann::json fromPreset =
      nlohmann::json::parse(runCliLine("rates --arm PRR" + rates).out);
  EXPECT_EQ(fromScenario["qdot"], fromPreset["qdot"]);
}

TEST(RatesWithScenarioArm, AFileWithItsOwnArm) {
  const TempDirectory directory;
  const std::string file = directory.write("four.json", R"({
    "version": 1, "name": "four",
    "arm": {"name": "RRRR", "joints": [{"type": "R", "length": 0.5}, {"type": "R", "length": 0.5},
                                       {"type": "R", "length": 0.5}, {"type": "R", "length": 0.5}]},
    "initial_posture": [0.1, 0.2, 0.3, 0.4], "target": [1, 1], "method": {"name": "dls"}
  })");
  const CliRun run = runCliArgs({"rates", "--arm", file, "--xdot", "0.1,0", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["problem"]["arm"], "RRRR");
  EXPECT_EQ(report["qdot"].size(), 4u);
  EXPECT_EQ(report["qdot_units"], nlohmann::json({"rad/s", "rad/s", "rad/s", "rad/s"}));
}

TEST(RatesWithScenarioArm, AnUnusableArmIsBadInput) {
  const CliRun unknown = runCliLine("rates --arm XYZ --xdot 0.5,0");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(lineCount(unknown.err), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("--arm: unknown arm 'XYZ' (choose PRR or RRP or a scenario)"),
            std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("looked in"), std::string::npos) << unknown.err;

  const TempDirectory directory;
  const std::string broken = directory.write("broken.json", "{\"version\": 1,");
  const CliRun malformed = runCliArgs({"rates", "--arm", broken, "--xdot", "0.5,0"});
  EXPECT_EQ(malformed.exitCode, 2);
  EXPECT_NE(malformed.err.find("--arm: " + broken + ":1:"), std::string::npos) << malformed.err;
}

}  // namespace
}  // namespace redlab::cli::testing
