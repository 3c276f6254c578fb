#pragma once
// The words a scenario file uses for the core's enumerations. The reader and the writer share
// these tables, so a name can only be spelt one way.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/task_description.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/integrator_names.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"

namespace redlab::scenario_detail {

template <typename Value>
struct Named {
  Value value;
  const char* key;
};

template <typename Value>
using NameTable = std::vector<Named<Value>>;

inline const NameTable<JointType>& jointTypeNames() {
  static const NameTable<JointType> table = {{JointType::Revolute, "R"},
                                             {JointType::Prismatic, "P"}};
  return table;
}

inline const NameTable<PathType>& pathTypeNames() {
  static const NameTable<PathType> table = {{PathType::Line, pathTypeKey(PathType::Line)},
                                            {PathType::Polyline, pathTypeKey(PathType::Polyline)},
                                            {PathType::Circle, pathTypeKey(PathType::Circle)}};
  return table;
}

inline const NameTable<CircleDirection>& circleDirectionNames() {
  using Direction = CircleDirection;
  static const NameTable<Direction> table = {
      {Direction::CounterClockwise, circleDirectionKey(Direction::CounterClockwise)},
      {Direction::Clockwise, circleDirectionKey(Direction::Clockwise)}};
  return table;
}

inline const NameTable<TaskSpace>& taskSpaceNames() {
  static const NameTable<TaskSpace> table = {{TaskSpace::Position, "position"},
                                             {TaskSpace::PositionOrientation, "pose"}};
  return table;
}

// The integrators' words are public (integrator_names.h): the CLI's --integrator takes them too.
inline const NameTable<Integrator>& integratorNames() {
  static const NameTable<Integrator> table = [] {
    NameTable<Integrator> names;
    for (const IntegratorName& name : integratorCatalogue())
      names.push_back({name.integrator, name.key});
    return names;
  }();
  return table;
}

// The task types' words are the task catalogue's keys (task_description.h).
inline const NameTable<ScenarioTask::Type>& taskTypeNames() {
  static const NameTable<ScenarioTask::Type> table = [] {
    NameTable<ScenarioTask::Type> names;
    for (const TaskDescription& description : taskCatalogue())
      names.push_back({description.type, description.key});
    return names;
  }();
  return table;
}

// The words of a choice parameter of a task, as the catalogue lists them.
template <typename Value>
NameTable<Value> choiceNames(const TaskParameter& parameter) {
  NameTable<Value> names;
  for (const TaskChoice& choice : parameter.choices)
    names.push_back({static_cast<Value>(choice.value), choice.key});
  return names;
}

inline const NameTable<CriticalPointRule>& criticalPointNames() {
  static const NameTable<CriticalPointRule> table =
      choiceNames<CriticalPointRule>(taskParameter(TaskType::Obstacles, TaskField::CriticalPoint));
  return table;
}

inline const NameTable<ScenarioCost::Type>& costTypeNames() {
  static const NameTable<ScenarioCost::Type> table = {{ScenarioCost::Type::Quadratic, "quadratic"},
                                                      {ScenarioCost::Type::PNorm, "p_norm"}};
  return table;
}

// The lesson's words are lesson.h's (lessonModeName() and its siblings); these tables list
// the values a file may name, so the reader's "expected one of" and the writer agree.
inline const NameTable<LessonMode>& lessonModeNames() {
  static const NameTable<LessonMode> table = [] {
    NameTable<LessonMode> names;
    for (LessonMode mode : {LessonMode::Live, LessonMode::Rates, LessonMode::Trajectory})
      names.push_back({mode, lessonModeName(mode)});
    return names;
  }();
  return table;
}

// LessonView::None is the absent "view", never a word of the file.
inline const NameTable<LessonView>& lessonViewNames() {
  static const NameTable<LessonView> table = [] {
    NameTable<LessonView> names;
    for (LessonView view :
         {LessonView::JointPositions, LessonView::JointRates, LessonView::Position,
          LessonView::Velocity, LessonView::TrackingError, LessonView::Svd, LessonView::Matrices,
          LessonView::SelfMotion, LessonView::Compare})
      names.push_back({view, lessonViewName(view)});
    return names;
  }();
  return table;
}

inline const NameTable<LessonHighlight::Kind>& highlightKindNames() {
  using Kind = LessonHighlight::Kind;
  static const NameTable<Kind> table = [] {
    NameTable<Kind> names;
    for (Kind kind :
         {Kind::Link, Kind::Joint, Kind::Obstacle, Kind::LimitBuffer, Kind::Target, Kind::Matrix})
      names.push_back({kind, highlightKindName(kind)});
    return names;
  }();
  return table;
}

inline const NameTable<AnswerKind>& answerKindNames() {
  static const NameTable<AnswerKind> table = [] {
    NameTable<AnswerKind> names;
    for (AnswerKind kind :
         {AnswerKind::DegreeOfRedundancy, AnswerKind::Jacobian, AnswerKind::JointRates,
          AnswerKind::FinalPosture, AnswerKind::FinalPosition})
      names.push_back({kind, answerKindName(kind)});
    return names;
  }();
  return table;
}

/// The languages a lesson text may be given in: the app's, English first and required.
inline const std::vector<const char*>& lessonLanguageKeys() {
  static const std::vector<const char*> keys = {"en", "de"};
  return keys;
}

template <typename Value>
std::optional<Value> valueOf(const NameTable<Value>& table, const std::string& key) {
  for (const auto& entry : table)
    if (key == entry.key)
      return entry.value;
  return std::nullopt;
}

template <typename Value>
const char* keyOf(const NameTable<Value>& table, Value value) {
  for (const auto& entry : table)
    if (entry.value == value)
      return entry.key;
  return "?";
}

/// "\"a\", \"b\" or \"c\"", for "expected one of" messages.
template <typename Value>
std::string keyList(const NameTable<Value>& table) {
  std::string list;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0)
      list += i + 1 == table.size() ? " or " : ", ";
    list += std::string("\"") + table[i].key + "\"";
  }
  return list;
}

/// The longest "name" (and lesson exercise "id") a file may give.
inline constexpr std::size_t kMaxNameLength = 64;

/// The characters of a "name" (and of an exercise "id"): letters, digits, '.', '-' and '_'.
/// A name is also a file's stem and an id is typed on the command line, so both must be safe
/// on every system and in every shell.
inline bool isNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '-' || c == '_';
}

/// What the format's rule for "name" says of `name` (1 to kMaxNameLength name characters, not
/// starting with '.'), or empty when it is a name.
inline std::string nameProblem(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength)
    return "must have 1 to " + std::to_string(kMaxNameLength) + " characters";
  if (!std::all_of(name.begin(), name.end(), isNameCharacter) || name.front() == '.')
    return "use letters, digits, '.', '-' and '_' only, not starting with '.' (the name is "
           "also the file name)";
  return {};
}

/// The member of "method" read by every method, not a catalogue parameter: the rank tolerance
/// of the pseudo-inverse (Eq. 2.15-2.17), listed after the two lambdas.
inline constexpr const char* kRankToleranceField = "rank_tolerance";

/// The members of a file's "method" object that hold a parameter, one per file field, in the
/// order of ParameterField (the reader's and the writer's order). Two settings share the name
/// "lambda" (dls's and the priority methods'); a method reads and writes the one it has
/// (methodParameterFor()).
inline const std::vector<const MethodParameter*>& methodFileParameters() {
  static const std::vector<const MethodParameter*> parameters = [] {
    std::vector<const MethodParameter*> found;
    for (const MethodParameter* parameter : settingParameters()) {
      const std::string field = parameter->fileField;
      if (std::none_of(found.begin(), found.end(),
                       [&](const MethodParameter* other) { return field == other->fileField; }))
        found.push_back(parameter);
    }
    return found;
  }();
  return parameters;
}

/// The parameter that `info`'s method keeps in the file field of `shared`: its own when it has
/// one of that name, else `shared` (kept, as every file field is, whatever the method).
inline const MethodParameter& methodParameterFor(const MethodInfo& info,
                                                 const MethodParameter& shared) {
  for (const MethodParameter& own : info.parameters)
    if (std::string(own.fileField) == shared.fileField)
      return own;
  return shared;
}

}  // namespace redlab::scenario_detail
