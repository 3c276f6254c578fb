// Every shipped scenario carries a lesson a class can be walked through: 3 to 8 steps that
// load with nothing left out, whose figures the core computes, and exercise ids that no other file
// uses.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "redlab/lesson/lesson_figures.h"
#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

// A lesson shorter than three steps says too little to teach from; more than eight is a
// lecture of its own.
constexpr std::size_t kFewestSteps = 3;
constexpr std::size_t kMostSteps = 8;

// The files of listScenarioFiles() that lie in the source tree's resources/scenarios.
std::vector<std::string> sourceTreeScenarios() {
  const std::filesystem::path shipped =
      std::filesystem::path(REDLAB_DOCS_DIR).parent_path() / "resources" / "scenarios";
  std::vector<std::string> files;
  std::error_code error;
  for (const std::string& file : listScenarioFiles())
    if (std::filesystem::equivalent(std::filesystem::path(file).parent_path(), shipped, error))
      files.push_back(file);
  return files;
}

TEST(ShippedLessons, EveryFileHasALessonWhoseStepsCompute) {
  const std::vector<std::string> files = sourceTreeScenarios();
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    Scenario scenario;
    try {
      scenario = loadScenarioFile(file);
    } catch (const ScenarioError& error) {
      ADD_FAILURE() << error.what();
      continue;
    }
    if (!scenario.lesson) {
      ADD_FAILURE() << "no lesson";
      continue;
    }
    // The reader leaves out what disagrees with the scene, with a warning; a shipped lesson
    // has nothing left out.
    for (const std::string& warning : scenario.warnings)
      EXPECT_NE(warning.rfind("lesson", 0), 0u) << warning;
    const std::size_t steps = scenario.lesson->steps.size();
    EXPECT_GE(steps, kFewestSteps);
    EXPECT_LE(steps, kMostSteps);
    for (std::size_t i = 0; i < steps; ++i)
      EXPECT_NO_THROW(lessonFigures(scenario, scenario.lesson->steps[i])) << "step " << i + 1;
  }
}

TEST(ShippedLessons, ExerciseIdsAreUniqueAcrossFiles) {
  std::map<std::string, std::string> owner;  // id -> the file that gave it first
  for (const std::string& file : sourceTreeScenarios()) {
    const Scenario scenario = loadScenarioFile(file);
    if (!scenario.lesson)
      continue;  // the test above reports it
    for (const LessonStep& step : scenario.lesson->steps)
      if (step.exercise) {
        const auto [entry, added] = owner.emplace(step.exercise->id, file);
        EXPECT_TRUE(added) << "exercise id \"" << step.exercise->id << "\" is in " << entry->second
                           << " and in " << file;
      }
  }
}

}  // namespace
}  // namespace redlab
