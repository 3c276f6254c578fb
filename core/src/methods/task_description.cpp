#include "redlab/methods/task_description.h"

#include <stdexcept>

#include "redlab/methods/tasks/obstacle_task.h"

namespace redlab {
namespace {

std::vector<TaskDescription> buildTaskCatalogue() {
  const TaskParameter orientationRate{
      TaskField::Rate,
      "rate",
      "ż",
      "rad/s",
      TaskValue::Number,
      0.0,
      ValueBound::Any,
      "2.37",
      "Desired rate ż = dφ/dt of the end-effector orientation (Example 2.3)",
      ValueBound::Any,
      "ż (orientation)",
      "ż",
      true};
  const TaskParameter orientationWeight{TaskField::Weight,
                                        "weight",
                                        "W_c",
                                        "",
                                        TaskValue::Number,
                                        1.0,
                                        ValueBound::NonNegative,
                                        "2.56",
                                        "Weight W_c of the orientation row",
                                        ValueBound::Positive,
                                        "W_c (orientation)",
                                        "W_c",
                                        true};
  const TaskParameter heldJoints{TaskField::Joints,
                                 "joints",
                                 "joints",
                                 "",
                                 TaskValue::JointList,
                                 0.0,
                                 ValueBound::Any,
                                 "2.75",
                                 "The held joints, numbered from 1; every joint when left out",
                                 ValueBound::Any,
                                 "joints",
                                 "Joints",
                                 false};
  const TaskParameter jointRates{TaskField::Rates,
                                 "rates",
                                 "ż",
                                 "",
                                 TaskValue::RowList,
                                 0.0,
                                 ValueBound::Any,
                                 "2.77",
                                 "Desired rate ż of each held joint, in its units per second",
                                 ValueBound::Any,
                                 "ż (joint positions)",
                                 "ż",
                                 false};
  const TaskParameter jointWeights{
      TaskField::Weights,
      "weights",
      "W_c",
      "",
      TaskValue::RowList,
      1.0,
      ValueBound::NonNegative,
      "2.56",
      "diag(W_c): the weight of each held joint's row; 0 makes a row inactive",
      ValueBound::NonNegative,
      "W_c (joint positions)",
      "W_c",
      false};
  const TaskParameter w0{TaskField::W0,
                         "w0",
                         "W_0",
                         "",
                         TaskValue::Number,
                         50.0,  // Example 2.7
                         ValueBound::Positive,
                         "2.74",
                         "W_0 of Eq. 2.74: the weight inside a buffer's inner edge",
                         ValueBound::Positive,
                         "W_0",
                         "W_0",
                         true};
  const TaskParameter limitRecovery{
      TaskField::RecoveryGain,
      "recovery_gain",
      "k_q",
      "1/s",
      TaskValue::Number,
      0.0,
      ValueBound::NonNegative,
      "2.77",
      "Recovery gain k_q: a joint beyond a limit asks for ż = -k_q (q - q_limit).\n0 is the "
      "book's task (Eq. 2.74-2.77), which only stops it moving further.",
      ValueBound::NonNegative,
      "k_q",
      "Recovery k_q",
      false};
  const TaskParameter obstacleWeight{TaskField::Weight,
                                     "weight",
                                     "W_c",
                                     "",
                                     TaskValue::Number,
                                     1000.0,  // Example 2.9
                                     ValueBound::Positive,
                                     "2.56",
                                     "Weight W_c of each active obstacle row",
                                     ValueBound::Positive,
                                     "W_c (obstacles)",
                                     "W_c",
                                     true};
  const TaskParameter criticalPoint{
      TaskField::CriticalPoint,
      "critical_point",
      "critical point",
      "",
      TaskValue::Choice,
      0.0,  // clamp: the true distance to a physical link
      ValueBound::Any,
      "2.100-2.101",
      "Where the critical point of Eq. 2.100 may lie: on the link segment, or anywhere on its "
      "line as the book computes it",
      ValueBound::Any,
      "critical point",
      "Critical point",
      true,
      {{static_cast<int>(CriticalPointRule::ClampToLink), "clamp", "Clamp to the link"},
       {static_cast<int>(CriticalPointRule::InfiniteLine), "line", "Infinite line (book, E7)"}}};
  const TaskParameter pushOut{
      TaskField::RecoveryGain,
      "recovery_gain",
      "k_r",
      "1/s",
      TaskValue::Number,
      0.0,
      ValueBound::NonNegative,
      "2.106",
      "Push-out gain k_r: a link inside a surface of influence is pushed out at d-dot = k_r "
      "(r_o - d).\n0 is the book's task (Eq. 2.106), which only stops the approach.",
      ValueBound::NonNegative,
      "k_r",
      "Push-out k_r",
      false};

  return {
      {TaskType::Orientation,
       "orientation",
       "Orientation",
       "Eq. 2.37-2.38",
       "Hold orientation φ (Eq. 2.37)",
       false,
       {orientationRate, orientationWeight}},
      {TaskType::JointPositions,
       "joint_positions",
       "Joint positions",
       "Eq. 2.75-2.77",
       "Hold the joints (Eq. 2.75)",
       false,
       {heldJoints, jointRates, jointWeights}},
      {TaskType::JointLimits,
       "joint_limits",
       "Joint-limit avoidance",
       "Eq. 2.74-2.77",
       "Joint-limit avoidance (Sec. 2.4.1)",
       true,
       {w0, limitRecovery}},
      {TaskType::Obstacles,
       "obstacles",
       "Obstacle avoidance",
       "Eq. 2.99-2.110",
       "Obstacle avoidance (Sec. 2.4.2)",
       true,
       {obstacleWeight, criticalPoint, pushOut}},
  };
}

}  // namespace

const TaskChoice* TaskParameter::choice(int wanted) const {
  for (const TaskChoice& candidate : choices)
    if (candidate.value == wanted)
      return &candidate;
  return nullptr;
}

const TaskChoice& TaskParameter::defaultChoice() const {
  const auto index = static_cast<std::size_t>(defaultValue);
  if (value != TaskValue::Choice || index >= choices.size())
    throw std::logic_error("not a choice parameter");
  return choices[index];
}

const TaskParameter* TaskDescription::parameter(TaskField field) const {
  for (const TaskParameter& candidate : parameters)
    if (candidate.field == field)
      return &candidate;
  return nullptr;
}

const std::vector<TaskDescription>& taskCatalogue() {
  static const std::vector<TaskDescription> catalogue = buildTaskCatalogue();
  return catalogue;
}

const TaskDescription& taskDescription(TaskType type) {
  for (const TaskDescription& description : taskCatalogue())
    if (description.type == type)
      return description;
  throw std::invalid_argument("unknown task type");
}

const TaskParameter& taskParameter(TaskType type, TaskField field) {
  if (const TaskParameter* parameter = taskDescription(type).parameter(field))
    return *parameter;
  throw std::invalid_argument(std::string("the ") + taskDescription(type).key +
                              " task has no such parameter");
}

std::optional<TaskType> taskTypeFromKey(const std::string& key) {
  for (const TaskDescription& description : taskCatalogue())
    if (key == description.key)
      return description.type;
  return std::nullopt;
}

}  // namespace redlab
