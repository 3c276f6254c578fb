#pragma once
/// \file
/// What each additional task is, said once, beside the method catalogue (method_description.h):
/// its key as a scenario file spells it, title, equations, and the parameters a file and the
/// app give it (file field, label, unit, allowed values, default, equation, help). The
/// scenario reader and writer, the session's task edits and the solver panel ask this
/// catalogue; the keys are listed once, in taskCatalogue() and docs/scenario-format.md's tasks
/// table (task_docs_test.cpp compares the two).

#include <optional>
#include <string>
#include <vector>

#include "redlab/methods/method_description.h"

namespace redlab {

/// The additional tasks of the chapter (tasks/).
enum class TaskType {
  Orientation,     ///< phi = sum of revolute angles (Eq. 2.37-2.38, Example 2.3).
  JointPositions,  ///< z = q, or chosen joints (Eq. 2.75-2.77).
  JointLimits,     ///< The part-time joint-limit task (Eq. 2.74-2.77).
  Obstacles,       ///< Obstacle avoidance (Eq. 2.99-2.110).
};

/// Where the value of a task parameter is kept (the members of ScenarioTask).
enum class TaskField {
  Rate,           ///< Orientation: z-dot^d, the desired rate of phi.
  Weight,         ///< Orientation and obstacles: W_c of the task's rows.
  Joints,         ///< Joint positions: the held joints.
  Rates,          ///< Joint positions: z-dot^d, one per row.
  Weights,        ///< Joint positions: diag(W_c), one per row.
  W0,             ///< Joint limits: W_0 of Eq. 2.74.
  CriticalPoint,  ///< Obstacles: where the critical point may lie (Eq. 2.100-2.101).
  RecoveryGain,   ///< Joint limits: k_q; obstacles: k_r.
};

/// What kind of value a task parameter has.
enum class TaskValue {
  Number,     ///< One number within the bound.
  RowList,    ///< One number per row of the task, each within the bound.
  JointList,  ///< Distinct joint numbers, 1 ... n in a file; empty means every joint.
  Choice,     ///< One of the parameter's choices.
};

/// One value a choice parameter may take.
struct TaskChoice {
  int value;          ///< The enumerator, e.g. static_cast<int>(CriticalPointRule::InfiniteLine).
  const char* key;    ///< As a file writes it: "clamp", "line".
  const char* label;  ///< As a menu shows it: "Clamp to the link".
};

/// One parameter of an additional task.
struct TaskParameter {
  TaskField field;        ///< Where the value is kept.
  const char* fileField;  ///< The member of the task's entry in a scenario file: "w0".
  const char* label;      ///< As the book writes it, UTF-8: "W_c", "W_0", "k_r".
  const char* unit;       ///< "rad/s", "1/s", or "" for a weight.
  TaskValue value;        ///< What kind of value it is.
  /// Of a number, or of every entry of a list, as the task applies it to an absent field; of a
  /// choice, the index of the default choice.
  double defaultValue;
  ValueBound bound;      ///< The values a file and the task class accept (of every entry).
  const char* equation;  ///< The book's equation that uses it, e.g. "2.74".
  const char* help;      ///< What it does (a tool tip; a second line where it needs one).
  /// The values the app's field accepts: stricter than `bound` for the orientation weight,
  /// since there the task's switch, not a zero weight, turns its row off.
  ValueBound formBound;
  /// Its name in a form where every task's fields stand together: "W_c (orientation)".
  const char* formLabel;
  /// The label of its row under the task's switch: "W_c", "Push-out k_r".
  const char* rowLabel;
  /// Written by the scenario writer even at its default: the book's own parameters, so that a
  /// saved file states W_0 or W_c as the example does. The others (the lists, which are empty
  /// when left to their default, and the recovery gains beyond the book) only when set, so
  /// that files without them stay as they were.
  bool writtenAlways;
  std::vector<TaskChoice> choices{};  ///< For TaskValue::Choice, in the order menus list them.

  /// The choice with `value`, or nullptr.
  const TaskChoice* choice(int value) const;
  /// The default choice (TaskValue::Choice only).
  const TaskChoice& defaultChoice() const;
};

/// An additional task and what it reads.
struct TaskDescription {
  TaskType type;
  const char* key;        ///< As a scenario file's "type" spells it: "joint_limits".
  const char* title;      ///< Human title: "Joint-limit avoidance".
  const char* equations;  ///< The book's equations: "Eq. 2.74-2.77".
  /// The label of its switch in the app, UTF-8: "Hold orientation φ (Eq. 2.37)".
  const char* formLabel;
  /// Its rows have zero weight while inactive (away from a limit or an obstacle), so they do not
  /// count towards the augmented Jacobian's n - m rows (Eq. 2.36).
  bool partTime;
  std::vector<TaskParameter> parameters;  ///< In the order a file lists them.

  /// The parameter kept in `field`, or nullptr when the task has none there.
  const TaskParameter* parameter(TaskField field) const;
};

/// All additional tasks, in the order of TaskType.
const std::vector<TaskDescription>& taskCatalogue();
/// The description of one task type.
const TaskDescription& taskDescription(TaskType type);
/// The parameter of `type` kept in `field`; throws std::invalid_argument when it has none.
const TaskParameter& taskParameter(TaskType type, TaskField field);
/// Looks a task type up by its file key (case-sensitive). Empty when unknown.
std::optional<TaskType> taskTypeFromKey(const std::string& key);

}  // namespace redlab
