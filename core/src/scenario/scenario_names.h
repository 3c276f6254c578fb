#pragma once
// The words a scenario file uses for the core's enumerations. The reader and the writer share
// these tables, so a name can only be spelt one way.

#include <optional>
#include <string>
#include <vector>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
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

inline const NameTable<ScenarioTask::Type>& taskTypeNames() {
  using Type = ScenarioTask::Type;
  static const NameTable<Type> table = {{Type::Orientation, "orientation"},
                                        {Type::JointPositions, "joint_positions"},
                                        {Type::JointLimits, "joint_limits"},
                                        {Type::Obstacles, "obstacles"}};
  return table;
}

inline const NameTable<CriticalPointRule>& criticalPointNames() {
  static const NameTable<CriticalPointRule> table = {{CriticalPointRule::ClampToLink, "clamp"},
                                                     {CriticalPointRule::InfiniteLine, "line"}};
  return table;
}

inline const NameTable<ScenarioCost::Type>& costTypeNames() {
  static const NameTable<ScenarioCost::Type> table = {{ScenarioCost::Type::Quadratic, "quadratic"},
                                                      {ScenarioCost::Type::PNorm, "p_norm"}};
  return table;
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

}  // namespace redlab::scenario_detail
