// `run` of a file with a live section: the section tunes the app's live loop only, so the CLI
// reads it without a word and plans the same run as without it; a bad section is bad input.

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace run_live_section_test {

TEST(RunLiveSection, AFileWithALiveSectionRunsAsTheSceneWithout) {
  TempDirectory directory;
  Scenario tuned = loadScenarioFile(findScenario("example-2.6"));
  tuned.name = "tuned";
  tuned.live = ScenarioLive{9.0, 0.2};
  const std::string text = toJson(tuned);
  ASSERT_NE(text.find("\"live\""), std::string::npos) << text;
  const std::string file = directory.write("tuned.json", text);

  const CliRun withLive = runCliArgs({"run", file, "--json"});
  ASSERT_EQ(withLive.exitCode, 0) << withLive.err;
  EXPECT_TRUE(withLive.err.empty()) << withLive.err;
  const CliRun without = runCliArgs({"run", "example-2.6", "--json"});
  ASSERT_EQ(without.exitCode, 0) << without.err;
  const nlohmann::json a = nlohmann::json::parse(withLive.out);
  const nlohmann::json b = nlohmann::json::parse(without.out);
  for (const char* key : {"q_final", "x_final", "steps", "residual", "reached"})
    EXPECT_EQ(a[key], b[key]) << key;
}

TEST(RunLiveSection, ABadLiveFieldIsBadInputThatNamesIt) {
  TempDirectory directory;
  Scenario tuned = loadScenarioFile(findScenario("example-2.6"));
  tuned.name = "bad";
  tuned.live = ScenarioLive{9.0, 0.2};
  std::string text = toJson(tuned);
  const std::string gain = "\"gain\": 9";
  const std::size_t at = text.find(gain);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, gain.size(), "\"gain\": -9");
  const std::string file = directory.write("bad.json", text);
  const CliRun run = runCliArgs({"run", file});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("live.gain: must be > 0, got -9"), std::string::npos) << run.err;
}

}  // namespace run_live_section_test
}  // namespace redlab::cli::testing
