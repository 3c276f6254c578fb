// The exercises of the scenario files in the search path, found by id.

#include <algorithm>
#include <exception>
#include <set>

#include "redlab/lesson/exercise_check.h"

namespace redlab {

std::vector<ExerciseEntry> listExercises() {
  std::vector<ExerciseEntry> entries;
  std::set<std::string> seen;
  for (const std::string& path : listScenarioFiles()) {
    Scenario scenario;
    try {
      scenario = loadScenarioFile(path);
    } catch (const std::exception&) {
      continue;  // `examples` reports a file that does not load; here it has no exercises.
    }
    if (!scenario.lesson)
      continue;
    const auto& steps = scenario.lesson->steps;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (!steps[i].exercise)
        continue;
      // An id in an earlier directory hides the same id later, as a file name does.
      if (!seen.insert(steps[i].exercise->id).second)
        continue;
      entries.push_back(
          ExerciseEntry{steps[i].exercise->id, scenario.name, path, static_cast<int>(i)});
    }
  }
  std::sort(entries.begin(), entries.end(),
            [](const ExerciseEntry& a, const ExerciseEntry& b) { return a.id < b.id; });
  return entries;
}

std::optional<ExerciseEntry> findExercise(const std::string& id) {
  for (ExerciseEntry& entry : listExercises())
    if (entry.id == id)
      return std::move(entry);
  return std::nullopt;
}

}  // namespace redlab
