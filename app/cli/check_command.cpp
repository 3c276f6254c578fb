#include "cli/check_command.h"

#include <algorithm>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/input_error.h"
#include "cli/json_numbers.h"
#include "cli/json_text.h"
#include "redlab/lesson/exercise_check.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/text/matrix_text.h"
#include "redlab/text/number_format.h"

namespace redlab::cli {
namespace {

std::string toleranceText(const ComponentCheck& component, const ExerciseAnswer& answer) {
  if (component.tolerance == 0.0)
    return "exact";
  if (answer.kind == AnswerKind::Jacobian)
    return "within " + formatNumber(component.tolerance) + " times max(1, |J|) at 20 postures";
  const std::string& unit = answer.units.at(static_cast<std::size_t>(component.index));
  return "within " + formatNumber(component.tolerance) + (unit.empty() ? "" : " " + unit);
}

// The remark after the label it starts with, which the line has just printed.
std::string withoutLabel(const ComponentCheck& component) {
  const std::string& remark = component.remark;
  if (remark.rfind(component.label, 0) != 0)
    return remark;
  std::size_t start = component.label.size();
  while (start < remark.size() && (remark[start] == ':' || remark[start] == ' '))
    ++start;
  return remark.substr(start);
}

std::vector<LabelledMatrix> shownSteps(const Scenario& scenario, const LessonExercise& exercise) {
  std::vector<LabelledMatrix> shown;
  for (LabelledMatrix& step : workedSteps(scenario, exercise))
    if (step.value.size() > 0)
      shown.push_back(std::move(step));
  return shown;
}

void writeText(const CheckOptions& options, const Scenario& scenario,
               const LessonExercise& exercise, const ExerciseAnswer& answer,
               const AnswerCheck& check, std::ostream& out) {
  out << options.id << ": " << (check.right ? "right" : "wrong") << '\n';
  std::size_t width = 0;
  for (const ComponentCheck& component : check.components)
    width = std::max(width, component.label.size());
  for (const ComponentCheck& component : check.components) {
    out << "  " << component.label << std::string(width - component.label.size() + 2, ' ')
        << (component.right ? "right" : "wrong") << "  (" << toleranceText(component, answer)
        << ")";
    if (!component.right)
      out << ": " << withoutLabel(component);
    out << '\n';
  }
  if (!options.steps)
    return;
  out << "Worked steps:\n";
  for (const LabelledMatrix& step : shownSteps(scenario, exercise))
    writeMatrix(out, step.asciiName, fullMatrix(step));
  if (answer.kind == AnswerKind::Jacobian)
    writeMatrix(out, "answer: J_e at the scene's posture", answer.value);
  else
    out << "answer: "
        << formatList(Eigen::Map<const Eigen::VectorXd>(answer.value.data(), answer.value.size()))
        << '\n';
}

void writeJson(const CheckOptions& options, const Scenario& scenario,
               const LessonExercise& exercise, const ExerciseAnswer& answer,
               const AnswerCheck& check, std::ostream& out) {
  OrderedJson report{{"id", options.id}, {"right", check.right}};
  OrderedJson components = OrderedJson::array();
  for (const ComponentCheck& component : check.components)
    components.push_back(OrderedJson{{"index", component.index},
                                     {"right", component.right},
                                     {"tolerance", jsonNumber(component.tolerance)}});
  report["components"] = std::move(components);
  report["message"] = check.message;
  if (options.steps) {
    OrderedJson steps = OrderedJson::object();
    for (const LabelledMatrix& step : shownSteps(scenario, exercise))
      steps[step.key] = jsonMatrix(fullMatrix(step));
    report["steps"] = std::move(steps);
    report["answer"] =
        answer.value.cols() == 1 ? jsonVector(answer.value.col(0)) : jsonMatrix(answer.value);
  }
  out << jsonText(report);
}

}  // namespace

int runCheckCommand(const CheckOptions& options, std::ostream& out) {
  const std::optional<ExerciseEntry> entry = findExercise(options.id);
  if (!entry)
    throw InputError("check", "no exercise '" + options.id +
                                  "' in the scenarios' lessons (see 'redundancy-cli exercises')");
  const Scenario scenario = loadScenarioFile(entry->scenarioPath);
  const LessonExercise& exercise =
      *scenario.lesson->steps.at(static_cast<std::size_t>(entry->step)).exercise;
  const AnswerCheck check = checkAnswer(scenario, exercise, options.answer);
  if (!check.inputProblem.empty())
    throw InputError("--answer", check.inputProblem);
  const ExerciseAnswer answer = exerciseAnswer(scenario, exercise);
  if (options.json)
    writeJson(options, scenario, exercise, answer, check, out);
  else
    writeText(options, scenario, exercise, answer, check, out);
  return check.right ? kExitOk : kExitWrongAnswer;
}

}  // namespace redlab::cli
