// A changed example saved to a file of its own: the name its file's stem gives under the
// format's rule, the "based on" title, the arm's name and the lesson it keeps.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "redlab/scenario/scenario.h"
#include "redlab/scenario/scenario_copy.h"
#include "redlab/session/arm_editing.h"

namespace redlab {
namespace scenario_copy_test {

// Whether the reader takes `name` as a scenario's name: the format's rule, asked of the reader
// itself rather than of a copy of it.
bool readerTakesName(const std::string& name) {
  Scenario scenario = loadScenarioFile(findScenario("example-2.6"));
  scenario.name = name;
  try {
    parseScenario(toJson(scenario), "copy");
  } catch (const ScenarioError&) {
    return false;
  }
  return true;
}

TEST(ScenarioNameForFile, ANameIsKeptAsItIs) {
  for (const std::string stem : {"example-2.9", "mine", "a.b_c-d", "Problem_2.6a"}) {
    EXPECT_EQ(scenarioNameForFile(stem), stem);
    EXPECT_TRUE(readerTakesName(stem)) << stem;
  }
}

TEST(ScenarioNameForFile, EveryStemGivesANameTheReaderTakes) {
  const std::vector<std::string> stems = {"my scene",    "  spaced  out  ",     ".hidden",     "..",
                                          "-dash-first", "Übung 2.9",           "a/b\\c:d*e?", "",
                                          "!!!",         std::string(200, 'x'), "tab\there"};
  for (const std::string& stem : stems) {
    const std::string name = scenarioNameForFile(stem);
    EXPECT_TRUE(readerTakesName(name)) << '"' << stem << "\" -> \"" << name << '"';
    EXPECT_LE(name.size(), 64u);
    EXPECT_NE(name.front(), '.');
  }
  EXPECT_EQ(scenarioNameForFile("my scene"), "my-scene");
  EXPECT_EQ(scenarioNameForFile("  spaced  out  "), "spaced-out");
  EXPECT_EQ(scenarioNameForFile(".hidden"), "hidden");
  EXPECT_EQ(scenarioNameForFile("Übung 2.9"), "bung-2.9");
  EXPECT_EQ(scenarioNameForFile(""), "scene");
  EXPECT_EQ(scenarioNameForFile("!!!"), "scene");
  EXPECT_EQ(scenarioNameForFile(std::string(200, 'x')), std::string(64, 'x'));
}

TEST(CopyOfExample, AnEditedArmIsNamedForWhatItIsAndTheCopyForItsFile) {
  const Scenario example = loadScenarioFile(findScenario("example-2.9"));
  ASSERT_EQ(example.problem.model.name, "PRR");
  ASSERT_TRUE(example.lesson.has_value());
  ArmModel arm = example.problem.model;
  arm.joints.push_back(Joint{JointType::Revolute, 0.3, std::nullopt});
  const Scenario edited = scenarioWithArm(example, arm);

  const Scenario copy = copyOfExample(edited, example, "my arm");
  EXPECT_EQ(copy.name, "my-arm");
  EXPECT_EQ(copy.title, "my-arm (based on " + example.title + ")");
  EXPECT_EQ(copy.problem.model.name, "custom 4-joint arm");
  EXPECT_EQ(copy.problem.model.name, customArmName(4));

  // Written and read back, the file says the same; the arm is no longer the preset "PRR".
  const std::string text = toJson(copy);
  const nlohmann::json written = nlohmann::json::parse(text);
  EXPECT_EQ(written["name"], "my-arm");
  ASSERT_TRUE(written["arm"].is_object()) << written["arm"];
  EXPECT_EQ(written["arm"]["name"], "custom 4-joint arm");
  EXPECT_EQ(written["arm"]["joints"].size(), 4u);
  const Scenario back = parseScenario(text, "my-arm.json");
  EXPECT_EQ(back.name, "my-arm");
  EXPECT_EQ(back.problem.model.dof(), 4);
  // The example's lesson comes along, step for step.
  ASSERT_TRUE(back.lesson.has_value());
  ASSERT_EQ(back.lesson->steps.size(), example.lesson->steps.size());
  for (std::size_t i = 0; i < back.lesson->steps.size(); ++i)
    EXPECT_EQ(back.lesson->steps[i].title.english, example.lesson->steps[i].title.english);
}

TEST(CopyOfExample, AnUnchangedArmKeepsItsNameAndOnlyTheNamesChange) {
  const Scenario example = loadScenarioFile(findScenario("example-2.9"));
  Scenario scene = example;
  scene.obstacles[0].centre.x() += 0.05;  // an edit that leaves the arm alone
  const Scenario copy = copyOfExample(scene, example, "moved");
  EXPECT_EQ(copy.problem.model.name, "PRR");
  EXPECT_EQ(nlohmann::json::parse(toJson(copy))["arm"], "PRR");
  // Apart from the name and the title, the copy is the scene.
  Scenario renamed = scene;
  renamed.name = copy.name;
  renamed.title = copy.title;
  EXPECT_TRUE(sameScenario(renamed, copy));
  // A changed limit is a changed arm, though the joints are the same in number.
  ArmModel limited = example.problem.model;
  limited.joints[1].limits = JointLimits{-1.0, 1.0, 0.1};
  const Scenario limitedCopy = copyOfExample(scenarioWithArm(example, limited), example, "limited");
  EXPECT_EQ(limitedCopy.problem.model.name, customArmName(3));
}

}  // namespace scenario_copy_test
}  // namespace redlab
