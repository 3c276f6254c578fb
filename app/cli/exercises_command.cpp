#include "cli/exercises_command.h"

#include <algorithm>
#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/json_numbers.h"
#include "cli/json_text.h"
#include "redlab/lesson/exercise_check.h"

namespace redlab::cli {
namespace {

struct Listed {
  ExerciseEntry entry;
  const char* kind;
  std::string question;
};

std::vector<Listed> listed() {
  std::vector<Listed> rows;
  for (ExerciseEntry& entry : listExercises()) {
    // listExercises() loaded the file a moment ago; the question is not part of its entry.
    const Scenario scenario = loadScenarioFile(entry.scenarioPath);
    const LessonExercise& exercise =
        *scenario.lesson->steps.at(static_cast<std::size_t>(entry.step)).exercise;
    rows.push_back({std::move(entry), answerKindName(exercise.answer), exercise.question.english});
  }
  return rows;
}

}  // namespace

int runExercisesCommand(bool json, std::ostream& out) {
  const std::vector<Listed> rows = listed();
  if (json) {
    OrderedJson list = OrderedJson::array();
    for (const Listed& row : rows)
      list.push_back(OrderedJson{{"id", row.entry.id},
                                 {"scene", row.entry.scenarioName},
                                 {"answer", row.kind},
                                 {"question", row.question}});
    out << jsonText(list);
    return kExitOk;
  }
  std::size_t idWidth = 0;
  std::size_t sceneWidth = 0;
  for (const Listed& row : rows) {
    idWidth = std::max(idWidth, row.entry.id.size());
    sceneWidth = std::max(sceneWidth, row.entry.scenarioName.size());
  }
  for (const Listed& row : rows)
    out << row.entry.id << std::string(idWidth - row.entry.id.size() + 2, ' ')
        << row.entry.scenarioName
        << std::string(sceneWidth - row.entry.scenarioName.size() + 2, ' ') << row.question << '\n';
  if (rows.empty())
    out << "no exercises: no scenario in the search path has a lesson with one\n";
  return kExitOk;
}

}  // namespace redlab::cli
