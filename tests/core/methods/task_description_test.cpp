// The task catalogue: its keys, defaults and bounds, and the scenario reader and writer that
// follow it.

#include <gtest/gtest.h>

#include <string>

#include "redlab/methods/task_description.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

// A one-task scene on the PRR arm; `task` is the task's JSON object.
std::string sceneWithTask(const std::string& task) {
  return R"({"version": 1, "name": "t", "title": "t", "description": "",
             "arm": "PRR", "initial_posture": [0, 0.5, 0.5], "target": [1, 0.5],
             "method": {"name": "config"}, "tasks": [)" +
         task + R"(], "obstacles": [{"centre": [2, 2], "radius": 0.1}]})";
}

TEST(TaskDescription, EveryTypeIsFoundByItsKeyInTheOrderOfTheEnum) {
  int index = 0;
  for (const TaskDescription& description : taskCatalogue()) {
    EXPECT_EQ(static_cast<int>(description.type), index++) << description.key;
    EXPECT_EQ(taskTypeFromKey(description.key), description.type);
    EXPECT_EQ(&taskDescription(description.type), &description);
  }
  EXPECT_FALSE(taskTypeFromKey("joint_limit").has_value());
}

TEST(TaskDescription, DefaultsLieWithinTheBoundsAndTheFormIsNoLooserThanTheFile) {
  for (const TaskDescription& description : taskCatalogue())
    for (const TaskParameter& parameter : description.parameters) {
      SCOPED_TRACE(std::string(description.key) + "." + parameter.fileField);
      if (parameter.value == TaskValue::Choice) {
        EXPECT_FALSE(parameter.choices.empty());
        EXPECT_NE(parameter.choice(parameter.defaultChoice().value), nullptr);
        continue;
      }
      EXPECT_TRUE(withinBound(parameter.defaultValue, parameter.bound));
      EXPECT_TRUE(withinBound(parameter.defaultValue, parameter.formBound));
      // What the app's field accepts, a file accepts too.
      for (double value : {-1.0, 0.0, 1.0}) {
        if (withinBound(value, parameter.formBound)) {
          EXPECT_TRUE(withinBound(value, parameter.bound)) << value;
        }
      }
      EXPECT_NE(parameter.help[0], '\0');
      EXPECT_NE(parameter.rowLabel[0], '\0');
    }
}

TEST(TaskDescription, TheBooksValuesAreTheDefaults) {
  EXPECT_EQ(taskParameter(TaskType::JointLimits, TaskField::W0).defaultValue, 50.0);      // Ex. 2.7
  EXPECT_EQ(taskParameter(TaskType::Obstacles, TaskField::Weight).defaultValue, 1000.0);  // 2.9
  EXPECT_EQ(taskParameter(TaskType::Obstacles, TaskField::RecoveryGain).defaultValue, 0.0);
  EXPECT_EQ(taskParameter(TaskType::Obstacles, TaskField::CriticalPoint).defaultChoice().value,
            static_cast<int>(CriticalPointRule::ClampToLink));
  EXPECT_THROW(taskParameter(TaskType::Orientation, TaskField::W0), std::invalid_argument);
}

// An entry that gives only its type reads to the catalogue's defaults, and writes back the
// book's parameters (TaskParameter::writtenAlways) and nothing else.
TEST(TaskDescription, AnEntryWithOnlyItsTypeReadsTheDefaultsAndWritesTheBooksFields) {
  for (const TaskDescription& description : taskCatalogue()) {
    SCOPED_TRACE(description.key);
    const Scenario scenario = parseScenario(
        sceneWithTask(std::string(R"({"type": ")") + description.key + "\"}"), "<test>");
    ASSERT_EQ(scenario.tasks.size(), 1u);
    const ScenarioTask& read = scenario.tasks[0];
    const ScenarioTask expected = defaultTask(description.type);
    EXPECT_EQ(read.type, description.type);
    const std::string written = toJson(scenario);
    for (const TaskParameter& parameter : description.parameters) {
      if (parameter.value == TaskValue::Number) {
        EXPECT_EQ(taskNumber(read, parameter.field), taskNumber(expected, parameter.field))
            << parameter.fileField;
      }
      const std::string member = std::string("\"") + parameter.fileField + "\": ";
      const std::size_t entry = written.find(std::string("\"type\": \"") + description.key);
      ASSERT_NE(entry, std::string::npos) << written;
      const std::string line = written.substr(entry, written.find('}', entry) - entry);
      EXPECT_EQ(line.find(member) != std::string::npos, parameter.writtenAlways)
          << parameter.fileField << " in " << line;
    }
    EXPECT_EQ(read.criticalPoint, expected.criticalPoint);
    EXPECT_EQ(read.rates.size(), 0);
    EXPECT_EQ(read.weights.size(), 0);
    EXPECT_TRUE(read.joints.empty());
  }
}

TEST(TaskDescription, TheReaderRefusesAValueOutsideTheBoundNamingTheField) {
  for (const TaskDescription& description : taskCatalogue())
    for (const TaskParameter& parameter : description.parameters) {
      if (parameter.value != TaskValue::Number || parameter.bound == ValueBound::Any)
        continue;
      const std::string bad = parameter.bound == ValueBound::Positive ? "0" : "-1";
      const std::string task = std::string(R"({"type": ")") + description.key + "\", \"" +
                               parameter.fileField + "\": " + bad + "}";
      try {
        parseScenario(sceneWithTask(task), "t.json");
        ADD_FAILURE() << task << " was accepted";
      } catch (const ScenarioError& error) {
        EXPECT_EQ(error.field(), std::string("tasks[0].") + parameter.fileField) << error.what();
      }
    }
}

}  // namespace
}  // namespace redlab
