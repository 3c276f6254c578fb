// The scenario file's "live" section (format version 2): the live loop's K and speed limit
// written, read back and checked field by field, and the version rule that keeps a file
// without it readable by older builds.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "redlab/scenario/scenario.h"
#include "redlab/text/number_format.h"
#include "scenario_test_documents.h"

namespace redlab {
namespace live_section_test {

using scenario_test::edited;
using scenario_test::kBase;

// The base document with a live section added after its obstacles.
std::string withLive(const std::string& live, const std::string& version = "1") {
  std::string text = edited("\"version\": 1", "\"version\": " + version);
  const std::size_t end = text.rfind('}');
  text.insert(end, ",\n  \"live\": " + live + "\n");
  return text;
}

// The message parseScenario() throws for `text`, or "" when it reads.
std::string readProblem(const std::string& text) {
  try {
    parseScenario(text, "mine.json");
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

TEST(ScenarioLiveSection, AbsentSectionGivesTheLiveLoopsOwnDefaults) {
  const Scenario scenario = parseScenario(kBase, "base");
  const LiveStepOptions loop;
  EXPECT_EQ(scenario.live.gain, loop.gain);
  EXPECT_EQ(scenario.live.maxSpeed, loop.maxSpeed);
  EXPECT_TRUE(scenario.live.isDefault());
  // And the options the loop runs with are the loop's defaults, the frame's dt kept.
  LiveStepOptions base;
  base.timeStep = 0.01;
  const LiveStepOptions options = liveStepOptions(scenario.live, base);
  EXPECT_EQ(options.timeStep, 0.01);
  EXPECT_EQ(options.gain, loop.gain);
  EXPECT_EQ(options.maxSpeed, loop.maxSpeed);
}

TEST(ScenarioLiveSection, DefaultSectionKeepsTheFileAtVersionOneWithoutIt) {
  const Scenario scenario = parseScenario(kBase, "base");
  const nlohmann::json written = nlohmann::json::parse(toJson(scenario));
  EXPECT_EQ(written["version"], 1);
  EXPECT_FALSE(written.contains("live"));
  // A section that only repeats the defaults is not worth a newer version either.
  const Scenario repeated =
      parseScenario(withLive("{\"gain\": 4, \"max_speed\": 0.6}", "2"), "base");
  EXPECT_EQ(nlohmann::json::parse(toJson(repeated))["version"], 1);
}

TEST(ScenarioLiveSection, ChangedSectionIsWrittenAsVersionTwoAndReadsBackTheSame) {
  Scenario scenario = parseScenario(kBase, "base");
  scenario.live.gain = 7.25;
  scenario.live.maxSpeed = 0.35;
  const std::string text = toJson(scenario);
  const nlohmann::json written = nlohmann::json::parse(text);
  EXPECT_EQ(written["version"], kLiveFormatVersion);
  EXPECT_EQ(written["live"]["gain"], 7.25);
  EXPECT_EQ(written["live"]["max_speed"], 0.35);
  const Scenario back = parseScenario(text, "back");
  EXPECT_EQ(back.live.gain, 7.25);
  EXPECT_EQ(back.live.maxSpeed, 0.35);
  EXPECT_TRUE(sameScenario(scenario, back));
  EXPECT_EQ(toJson(back), text);
  // The section is part of what makes two scenes the same.
  Scenario other = back;
  other.live.maxSpeed = 0.36;
  EXPECT_FALSE(sameScenario(back, other));
}

TEST(ScenarioLiveSection, OneFieldGivenLeavesTheOtherAtItsDefault) {
  const Scenario scenario = parseScenario(withLive("{\"gain\": 9}", "2"), "base");
  EXPECT_EQ(scenario.live.gain, 9.0);
  EXPECT_EQ(scenario.live.maxSpeed, LiveStepOptions{}.maxSpeed);
}

TEST(ScenarioLiveSection, BadFieldsAreNamedWithTheProblem) {
  struct Case {
    const char* live;
    const char* field;
    const char* problem;
  };
  for (const Case& c :
       {Case{"{\"gain\": 0}", "live.gain", "must be > 0, got 0"},
        Case{"{\"gain\": -2}", "live.gain", "must be > 0, got -2"},
        Case{"{\"gain\": \"fast\"}", "live.gain", "number"},
        Case{"{\"max_speed\": 0}", "live.max_speed", "must be > 0, got 0"},
        Case{"{\"max_speed\": 1e13}", "live.max_speed", "at most"},
        Case{"{\"max_sped\": 1}", "live", "max_speed"}, Case{"[4, 0.6]", "live", "object"}}) {
    const std::string problem = readProblem(withLive(c.live, "2"));
    EXPECT_NE(problem.find(std::string("mine.json: ") + c.field), std::string::npos)
        << c.live << " -> " << problem;
    EXPECT_NE(problem.find(c.problem), std::string::npos) << c.live << " -> " << problem;
  }
}

TEST(ScenarioLiveSection, NeedsVersionTwoAsTheLessonDoes) {
  const std::string problem = readProblem(withLive("{\"gain\": 5}", "1"));
  EXPECT_NE(problem.find("mine.json: live: a live section needs \"version\": 2 (this file says 1)"),
            std::string::npos)
      << problem;
}

TEST(ScenarioLiveSection, TheFormatsTableGivesTheLoopsOwnDefaults) {
  std::ifstream file(std::string(REDLAB_DOCS_DIR) + "/scenario-format.md");
  ASSERT_TRUE(file.good());
  std::stringstream text;
  text << file.rdbuf();
  const LiveStepOptions loop;
  for (const std::string& row :
       {"| `gain` | number > 0 (1/s) | " + formatNumber(loop.gain) + " |",
        "| `max_speed` | number > 0 (m/s) | " + formatNumber(loop.maxSpeed) + " |"})
    EXPECT_NE(text.str().find(row), std::string::npos) << row;
}

}  // namespace live_section_test
}  // namespace redlab
