// toJson(): Scenario -> version-1 document (version 2 with a lesson or a live section other
// than the defaults), in the field order of docs/scenario-format.md; the method's and the
// tasks' members as their catalogues (method_description.h, task_description.h) name and order
// them. Numbers are written in the shortest form that reads back to the same double, so
// parseScenario(toJson(s)) reproduces s exactly.

#include <algorithm>
#include <cmath>
#include <string>

#include "redlab/methods/method_description.h"
#include "redlab/methods/task_description.h"
#include "redlab/scenario/scenario.h"
#include "scenario/scenario_names.h"

#include <nlohmann/json.hpp>

namespace redlab {

namespace {

using Json = nlohmann::ordered_json;
using scenario_detail::keyOf;

Json vectorJson(const Eigen::VectorXd& values) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    array.push_back(values[i]);
  return array;
}

// An infinite side of a one-sided limit is written as null ("no limit").
Json limitJson(double value) {
  return std::isinf(value) ? Json(nullptr) : Json(value);
}

bool equalModels(const ArmModel& a, const ArmModel& b) {
  if (a.name != b.name || a.dof() != b.dof())
    return false;
  for (int i = 0; i < a.dof(); ++i) {
    const Joint& x = a.joints[static_cast<std::size_t>(i)];
    const Joint& y = b.joints[static_cast<std::size_t>(i)];
    if (x.type != y.type || x.length != y.length || x.limits.has_value() || y.limits.has_value())
      return false;
  }
  return true;
}

Json armJson(const ArmModel& arm) {
  // An unchanged preset is written by name, as a person would.
  if (const auto preset = presetArm(arm.name); preset && equalModels(*preset, arm))
    return arm.name;
  Json joints = Json::array();
  for (const Joint& joint : arm.joints) {
    Json entry = {{"type", keyOf(scenario_detail::jointTypeNames(), joint.type)},
                  {"length", joint.length}};
    if (joint.limits)
      entry["limits"] = {{"lower", limitJson(joint.limits->lower)},
                         {"upper", limitJson(joint.limits->upper)},
                         {"buffer", joint.limits->buffer}};
    joints.push_back(std::move(entry));
  }
  Json object = Json::object();
  if (!arm.name.empty())
    object["name"] = arm.name;
  object["joints"] = std::move(joints);
  return object;
}

Json trajectoryJson(const TrajectoryPlan& plan) {
  Json trajectory = {{"period", plan.period},
                     {"intervals", plan.intervals},
                     {"deceleration", plan.deceleration},
                     {"integrator", keyOf(scenario_detail::integratorNames(), plan.integrator)},
                     {"reach_tolerance", plan.reachTolerance}};
  // A line does not use K_p; its files stay as they were unless someone set one.
  if (plan.path.type != PathType::Line || plan.pathGain != TrajectoryPlan{}.pathGain)
    trajectory["path_gain"] = plan.pathGain;
  return trajectory;
}

Json pointJson(const Eigen::Vector2d& point) {
  return Json::array({point.x(), point.y()});
}

Json pathJson(const TrajectoryPath& path) {
  Json entry = {{"type", keyOf(scenario_detail::pathTypeNames(), path.type)}};
  if (path.type == PathType::Polyline) {
    Json points = Json::array();
    for (const Eigen::Vector2d& point : path.points)
      points.push_back(pointJson(point));
    entry["points"] = std::move(points);
  } else if (path.type == PathType::Circle) {
    entry["centre"] = pointJson(path.centre);
    entry["cycles"] = path.cycles;
    entry["direction"] = keyOf(scenario_detail::circleDirectionNames(), path.direction);
  }
  return entry;
}

// The method's members as the catalogue describes them, in the reader's order (ParameterField).
// A scalar is written when the method reads it or it differs from its default, a list when it
// is set: every method keeps the others' values (docs/scenario-format.md), and a value left at
// its default reads back the same without being written.
Json methodJson(const ResolverSettings& settings) {
  const MethodInfo& info = methodInfo(settings.method);
  Json method = {{"name", info.key}};
  for (const MethodParameter* shared : scenario_detail::methodFileParameters()) {
    const MethodParameter& parameter = scenario_detail::methodParameterFor(info, *shared);
    if (parameter.size == ParameterSize::Scalar) {
      const double value = scalarParameter(settings, parameter.field);
      if (info.reads(parameter.field) || value != parameter.defaultValue)
        method[parameter.fileField] = value;
    } else if (const Eigen::VectorXd& values = listParameter(settings, parameter.field);
               values.size() > 0) {
      method[parameter.fileField] = vectorJson(values);
    }
    if (parameter.field == ParameterField::NullSpaceLambda && settings.rankTolerance >= 0.0)
      method[scenario_detail::kRankToleranceField] = settings.rankTolerance;
  }
  return method;
}

// A task's members as the task catalogue describes them, in its order: the book's parameters
// always, the others when they are set (TaskParameter::writtenAlways).
Json taskJson(const ScenarioTask& task) {
  const TaskDescription& description = taskDescription(task.type);
  Json entry = {{"type", description.key}};
  for (const TaskParameter& parameter : description.parameters) {
    const char* name = parameter.fileField;
    switch (parameter.value) {
      case TaskValue::Number: {
        const double value = taskNumber(task, parameter.field);
        if (parameter.writtenAlways || value != parameter.defaultValue)
          entry[name] = value;
        break;
      }
      case TaskValue::RowList:
        if (const Eigen::VectorXd& values = taskList(task, parameter.field); values.size() > 0)
          entry[name] = vectorJson(values);
        break;
      case TaskValue::JointList:
        if (!task.joints.empty()) {
          Json joints = Json::array();
          for (int joint : task.joints)
            joints.push_back(joint + 1);  // 1-based in the file
          entry[name] = std::move(joints);
        }
        break;
      case TaskValue::Choice: {
        const int value = static_cast<int>(task.criticalPoint);
        const TaskChoice* choice = parameter.choice(value);
        if (choice && (parameter.writtenAlways || value != parameter.defaultChoice().value))
          entry[name] = choice->key;
        break;
      }
    }
  }
  return entry;
}

Json costJson(const ScenarioCost& cost) {
  Json entry = {{"type", keyOf(scenario_detail::costTypeNames(), cost.type)}};
  if (cost.type == ScenarioCost::Type::PNorm)
    entry["p"] = cost.p;
  entry["centre"] = vectorJson(cost.centre);
  entry["range"] = vectorJson(cost.range);
  if (cost.gain.size() > 0)
    entry["gain"] = vectorJson(cost.gain);
  entry["step_gain"] = cost.stepGain;
  return entry;
}

Json obstacleJson(const Obstacle& obstacle) {
  Json entry = {{"centre", vectorJson(obstacle.centre)}, {"radius", obstacle.radius}};
  if (obstacle.bodyRadius)  // unset: the default derived from r_o, which follows the radius
    entry["body_radius"] = *obstacle.bodyRadius;
  if (!obstacle.velocity.isZero(0.0))
    entry["velocity"] = vectorJson(obstacle.velocity);
  if (!obstacle.links.empty()) {
    Json links = Json::array();
    for (int link : obstacle.links)
      links.push_back(link + 1);  // 1-based in the file
    entry["links"] = std::move(links);
  }
  return entry;
}

// A text without translations is the plain string a person writes; with them, the object
// with English first.
Json textJson(const LocalizedText& text) {
  if (text.translations.empty())
    return text.english;
  Json object = {{scenario_detail::lessonLanguageKeys().front(), text.english}};
  for (const auto& [language, translation] : text.translations)
    object[language] = translation;
  return object;
}

// Only what the step sets: an omitted field takes the scene's own on reading.
Json stateJson(const LessonState& state) {
  Json entry = Json::object();
  if (state.mode)
    entry["mode"] = lessonModeName(*state.mode);
  if (state.time)
    entry["time"] = *state.time;
  if (state.method)
    entry["method"] = methodJson(*state.method);
  if (state.compare)
    entry["compare"] = true;
  if (state.view != LessonView::None)
    entry["view"] = lessonViewName(state.view);
  if (!state.matrix.empty())
    entry["matrix"] = state.matrix;
  return entry;
}

Json highlightJson(const LessonHighlight& highlight) {
  using Kind = LessonHighlight::Kind;
  const char* key = highlightKindName(highlight.kind);
  switch (highlight.kind) {
    case Kind::Target:
      return {{key, true}};
    case Kind::Matrix:
      return {{key, highlight.matrix}};
    case Kind::Link:
    case Kind::Joint:
    case Kind::Obstacle:
    case Kind::LimitBuffer:
      break;
  }
  return {{key, highlight.index + 1}};  // 1-based in the file
}

Json exerciseJson(const LessonExercise& exercise) {
  Json entry = {{"id", exercise.id},
                {"question", textJson(exercise.question)},
                {"answer", answerKindName(exercise.answer)}};
  if (!exercise.reading.empty() || !exercise.reading.translations.empty())
    entry["reading"] = textJson(exercise.reading);
  return entry;
}

Json lessonJson(const Lesson& lesson) {
  Json steps = Json::array();
  for (const LessonStep& step : lesson.steps) {
    Json entry = {{"title", textJson(step.title)}, {"text", textJson(step.text)}};
    if (Json state = stateJson(step.state); !state.empty())
      entry["state"] = std::move(state);
    if (!step.highlights.empty()) {
      Json highlights = Json::array();
      for (const LessonHighlight& highlight : step.highlights)
        highlights.push_back(highlightJson(highlight));
      entry["highlight"] = std::move(highlights);
    }
    if (!step.watch.empty() || !step.watch.translations.empty())
      entry["watch"] = textJson(step.watch);
    if (step.exercise)
      entry["exercise"] = exerciseJson(*step.exercise);
    steps.push_back(std::move(entry));
  }
  return {{"steps", std::move(steps)}};
}

// Both members whenever the section is written: a person reading the file sees the loop whole.
Json liveJson(const ScenarioLive& live) {
  return {{"gain", live.gain}, {"max_speed", live.maxSpeed}};
}

Json scenarioJson(const Scenario& scenario) {
  // A file without a lesson and with the default live loop stays version 1, byte for byte as
  // before either section existed, and reads in older builds.
  const bool liveWritten = !scenario.live.isDefault();
  int version = 1;
  if (scenario.lesson)
    version = std::max(version, kLessonFormatVersion);
  if (liveWritten)
    version = std::max(version, kLiveFormatVersion);
  Json document = {{"version", version},
                   {"name", scenario.name},
                   {"title", scenario.title},
                   {"description", scenario.description},
                   {"arm", armJson(scenario.problem.model)},
                   {"task_space", keyOf(scenario_detail::taskSpaceNames(), scenario.problem.space)},
                   {"initial_posture", vectorJson(scenario.plan.initialPosture)}};
  // Along a path the target is its end point, derived on reading; a line needs its target.
  if (scenario.plan.path.type == PathType::Line)
    document["target"] = vectorJson(scenario.plan.target);
  else
    document["path"] = pathJson(scenario.plan.path);
  document["trajectory"] = trajectoryJson(scenario.plan);
  document["method"] = methodJson(scenario.problem.settings);
  if (scenario.velocity) {
    Json velocity = {{"task_rate", vectorJson(scenario.velocity->taskRate)}};
    if (scenario.velocity->secondary.size() > 0)
      velocity["secondary"] = vectorJson(scenario.velocity->secondary);
    document["velocity"] = std::move(velocity);
  }
  if (!scenario.tasks.empty()) {
    Json tasks = Json::array();
    for (const ScenarioTask& task : scenario.tasks)
      tasks.push_back(taskJson(task));
    document["tasks"] = std::move(tasks);
  }
  if (scenario.cost)
    document["cost"] = costJson(*scenario.cost);
  if (!scenario.variants.empty()) {
    Json compare = Json::array();
    for (const ScenarioVariant& variant : scenario.variants) {
      Json entry = {{"label", variant.label}, {"method", methodJson(variant.settings)}};
      if (variant.tasks) {
        Json tasks = Json::array();
        for (const ScenarioTask& task : *variant.tasks)
          tasks.push_back(taskJson(task));
        entry["tasks"] = std::move(tasks);
      }
      if (variant.replacesCost)
        entry["cost"] = variant.cost ? costJson(*variant.cost) : Json("none");
      compare.push_back(std::move(entry));
    }
    document["compare"] = std::move(compare);
  }
  if (!scenario.obstacles.empty()) {
    Json obstacles = Json::array();
    for (const Obstacle& obstacle : scenario.obstacles)
      obstacles.push_back(obstacleJson(obstacle));
    document["obstacles"] = std::move(obstacles);
  }
  if (liveWritten)
    document["live"] = liveJson(scenario.live);
  if (scenario.lesson)
    document["lesson"] = lessonJson(*scenario.lesson);
  return document;
}

std::string scalarText(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// The value on one line with ", " and ": " separators, as a person writes short objects.
std::string oneLine(const Json& value) {
  if (value.is_object()) {
    std::string out = "{";
    for (const auto& item : value.items())
      out += (out.size() > 1 ? ", " : "") + scalarText(Json(item.key())) + ": " +
             oneLine(item.value());
    return out + "}";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (const Json& element : value)
      out += (out.size() > 1 ? ", " : "") + oneLine(element);
    return out + "]";
  }
  return scalarText(value);
}

// nlohmann's indented dump puts every number of a vector on its own line. Like the shipped
// files, this writes a container on one line when it fits the 100 columns of the project's
// style (`used` columns are taken by the indent and the key), and expands it otherwise.
void writePretty(const Json& value, int indent, std::size_t used, std::string& out) {
  constexpr std::size_t kColumns = 100;
  const bool container = value.is_object() || value.is_array();
  if (!container || value.empty() || indent > 0) {
    const std::string line = oneLine(value);
    if (!container || value.empty() || used + line.size() + 1 <= kColumns) {
      out += line;
      return;
    }
  }
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  const bool isObject = value.is_object();
  out += isObject ? "{\n" : "[\n";
  bool first = true;
  for (const auto& item : value.items()) {
    out += first ? "" : ",\n";
    first = false;
    std::string lead = inner;
    if (isObject)
      lead += scalarText(Json(item.key())) + ": ";
    out += lead;
    writePretty(item.value(), indent + 2, lead.size(), out);
  }
  out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + (isObject ? "}" : "]");
}

}  // namespace

std::string toJson(const Scenario& scenario) {
  std::string out;
  writePretty(scenarioJson(scenario), 0, 0, out);
  out += '\n';
  return out;
}

}  // namespace redlab
