#include "cli/lesson_command.h"

#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/input_error.h"
#include "cli/json_numbers.h"
#include "cli/json_text.h"
#include "cli/rate_units.h"
#include "cli/scenario_argument.h"
#include "redlab/lesson/lesson_figures.h"
#include "redlab/methods/method_description.h"
#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/matrix_text.h"
#include "redlab/text/number_format.h"

namespace redlab::cli {
namespace {

// The parameters a file's "method" object holds for the method, by the names the `rates`
// reports give them; a list left at its default is left out, as the file leaves it out.
template <typename Visit>
void forEachParameter(const ResolverSettings& settings, Visit visit) {
  const MethodInfo& info = methodInfo(settings.method);
  for (const MethodParameter& parameter : info.parameters) {
    if (std::string(parameter.fileField).empty())
      continue;  // kept elsewhere in the file (W_c in the tasks, v in "velocity")
    if (parameter.size == ParameterSize::Scalar)
      visit(parameter.reportKey,
            Eigen::VectorXd::Constant(1, scalarParameter(settings, parameter.field)), true);
    else if (const Eigen::VectorXd& values = listParameter(settings, parameter.field);
             values.size() > 0)
      visit(parameter.reportKey, values, false);
  }
}

std::string methodText(const ResolverSettings& settings) {
  std::string parameters;
  forEachParameter(settings, [&](const char* key, const Eigen::VectorXd& values, bool scalar) {
    parameters += (parameters.empty() ? "" : ", ") + std::string(key) + " = " +
                  (scalar ? formatNumber(values[0]) : formatList(values));
  });
  const std::string key = methodInfo(settings.method).key;
  return parameters.empty() ? key : key + " (" + parameters + ")";
}

OrderedJson methodJson(const ResolverSettings& settings) {
  OrderedJson method;
  method["name"] = methodInfo(settings.method).key;
  forEachParameter(settings, [&](const char* key, const Eigen::VectorXd& values, bool scalar) {
    method[key] = scalar ? jsonNumber(values[0]) : jsonVector(values);
  });
  return method;
}

// "link 2", "limit buffer of joint 3", "matrix J_e": numbered from 1, as the file and the book.
std::string highlightText(const LessonHighlight& highlight) {
  using Kind = LessonHighlight::Kind;
  switch (highlight.kind) {
    case Kind::Link:
    case Kind::Joint:
    case Kind::Obstacle:
      return std::string(highlightKindName(highlight.kind)) + " " +
             std::to_string(highlight.index + 1);
    case Kind::LimitBuffer:
      return "limit buffer of joint " + std::to_string(highlight.index + 1);
    case Kind::Target:
      return "target";
    case Kind::Matrix:
      return "matrix " + highlight.matrix;
  }
  return "";
}

OrderedJson highlightJson(const LessonHighlight& highlight) {
  using Kind = LessonHighlight::Kind;
  OrderedJson entry;
  const char* key = highlightKindName(highlight.kind);
  if (highlight.kind == Kind::Target)
    entry[key] = true;
  else if (highlight.kind == Kind::Matrix)
    entry[key] = highlight.matrix;
  else
    entry[key] = highlight.index + 1;
  return entry;
}

void writeLine(std::ostream& out, const std::string& label, const std::string& text) {
  constexpr std::size_t kWidth = 13;
  const std::string head = "  " + label + ":";
  out << head << std::string(kWidth > head.size() ? kWidth - head.size() : 1, ' ') << text << '\n';
}

std::string stateText(const Scenario& scenario, const LessonState& state) {
  const LessonMode mode = lessonMode(scenario, state);
  std::string text = std::string("mode ") + lessonModeName(mode);
  if (mode == LessonMode::Trajectory)
    text += ", t = " + formatNumber(state.time.value_or(0.0)) + " s";
  text += ", method " + methodText(lessonSettings(scenario, state));
  if (state.compare)
    text += ", compare on";
  if (state.view != LessonView::None)
    text += std::string(", view ") + lessonViewName(state.view) +
            (state.matrix.empty() ? "" : " (" + state.matrix + ")");
  return text;
}

void writeFigures(const Scenario& scenario, const LessonFigures& figures, std::ostream& out) {
  const ArmModel& arm = scenario.problem.model;
  const TaskSpace space = scenario.problem.space;
  if (figures.trajectory) {
    const TrajectoryFigures& f = *figures.trajectory;
    writeLine(
        out, "At",
        "t_k = " + formatNumber(f.time) + " s (instant k = " + std::to_string(f.sample + 1) + ")");
    writeLine(out, "q", namedValues("q", f.q, jointPositionUnits(arm)));
    writeLine(out, "x", namedValues("x", f.x, taskPositionUnits(space)));
    writeLine(out, "x^d", namedValues("x", f.desired, taskPositionUnits(TaskSpace::Position)));
    writeLine(out, "|x - x^d|", formatFixed(f.errorMillimetres, 3) + " mm");
    if (f.runFailed)
      writeLine(out, "Run", "the method failed: " + f.runMessage);
  } else if (figures.rates) {
    const RatesFigures& f = *figures.rates;
    writeLine(out, "q", namedValues("q", f.q, jointPositionUnits(arm)));
    writeLine(out, "x-dot", namedValues("x", f.taskRate, taskRateUnits(space)));
    writeLine(out, "dq/dt", namedValues("q", f.jointRates, jointRateUnits(arm)));
    if (f.status != SolveStatus::Ok)
      writeLine(out, "Solve", std::string(toString(f.status)) + ": " + f.message);
  } else if (figures.live) {
    writeLine(out, "q", namedValues("q", figures.live->q, jointPositionUnits(arm)));
    writeLine(out, "x", namedValues("x", figures.live->x, taskPositionUnits(space)));
  }
}

void writeText(const Scenario& scenario, std::ostream& out) {
  const std::vector<LessonStep>& steps = scenario.lesson->steps;
  out << "Lesson of " << scenario.name << ": " << scenario.title << '\n';
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const LessonStep& step = steps[i];
    out << "\nStep " << i + 1 << " of " << steps.size() << ": " << step.title.english << '\n';
    out << step.text.english << '\n';
    writeLine(out, "State", stateText(scenario, step.state));
    if (!step.highlights.empty()) {
      std::string list;
      for (const LessonHighlight& highlight : step.highlights)
        list += (list.empty() ? "" : ", ") + highlightText(highlight);
      writeLine(out, "Highlight", list);
    }
    if (!step.watch.empty())
      writeLine(out, "Watch", step.watch.english);
    if (step.exercise) {
      writeLine(out, "Exercise",
                step.exercise->id + " (answer: " + answerKindName(step.exercise->answer) + ")");
      writeLine(out, "Question", step.exercise->question.english);
      if (!step.exercise->reading.empty())
        writeLine(out, "Reading", step.exercise->reading.english);
    }
    writeFigures(scenario, lessonFigures(scenario, step), out);
  }
}

OrderedJson figuresJson(const LessonFigures& figures) {
  OrderedJson entry;
  entry["mode"] = lessonModeName(figures.mode);
  if (figures.trajectory) {
    const TrajectoryFigures& f = *figures.trajectory;
    entry["instant"] = f.sample + 1;  // k, from 1 as the book counts the instants
    entry["time"] = jsonNumber(f.time);
    entry["q"] = jsonVector(f.q);
    entry["x"] = jsonVector(f.x);
    entry["x_desired"] = jsonVector(Eigen::VectorXd(f.desired));
    entry["error_mm"] = jsonNumber(f.errorMillimetres);
    entry["run_failed"] = f.runFailed;
    entry["message"] = f.runMessage;
  } else if (figures.rates) {
    const RatesFigures& f = *figures.rates;
    entry["q"] = jsonVector(f.q);
    entry["xdot"] = jsonVector(f.taskRate);
    entry["qdot"] = jsonVector(f.jointRates);
    entry["status"] = toString(f.status);
    entry["message"] = f.message;
  } else if (figures.live) {
    entry["q"] = jsonVector(figures.live->q);
    entry["x"] = jsonVector(figures.live->x);
  }
  return entry;
}

OrderedJson stepJson(const Scenario& scenario, const LessonStep& step) {
  OrderedJson entry;
  entry["title"] = step.title.english;
  entry["text"] = step.text.english;
  OrderedJson state;
  const LessonMode mode = lessonMode(scenario, step.state);
  state["mode"] = lessonModeName(mode);
  if (mode == LessonMode::Trajectory)
    state["time"] = jsonNumber(step.state.time.value_or(0.0));
  state["method"] = methodJson(lessonSettings(scenario, step.state));
  state["compare"] = step.state.compare;
  state["view"] = lessonViewName(step.state.view);
  if (!step.state.matrix.empty())
    state["matrix"] = step.state.matrix;
  OrderedJson highlights = OrderedJson::array();
  for (const LessonHighlight& highlight : step.highlights)
    highlights.push_back(highlightJson(highlight));
  state["highlight"] = std::move(highlights);
  state["watch"] = step.watch.english;
  entry["state"] = std::move(state);
  if (step.exercise)
    entry["exercise"] = {{"id", step.exercise->id},
                         {"question", step.exercise->question.english},
                         {"answer", answerKindName(step.exercise->answer)},
                         {"reading", step.exercise->reading.english}};
  entry["figures"] = figuresJson(lessonFigures(scenario, step));
  return entry;
}

}  // namespace

int runLessonCommand(const std::string& nameOrPath, bool json, std::ostream& out) {
  const Scenario scenario = loadScenarioArgument(nameOrPath);
  if (!scenario.lesson)
    throw InputError(nameOrPath, "the scenario has no lesson (" + scenario.source + ")");
  if (!json) {
    writeText(scenario, out);
    return kExitOk;
  }
  OrderedJson report;
  report["name"] = scenario.name;
  report["title"] = scenario.title;
  OrderedJson steps = OrderedJson::array();
  for (const LessonStep& step : scenario.lesson->steps)
    steps.push_back(stepJson(scenario, step));
  report["steps"] = std::move(steps);
  out << jsonText(report);
  return kExitOk;
}

}  // namespace redlab::cli
