// The "tasks", "cost" and "obstacles" sections of a scenario file (docs/scenario-format.md). A
// task's members are its parameters in the task catalogue (task_description.h): their file
// fields, bounds and defaults.

#include <algorithm>
#include <string>
#include <vector>

#include "redlab/methods/task_description.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {
namespace {

// Defaults of the cost's optional fields, as documented in docs/scenario-format.md (the tasks'
// are the task catalogue's, task_description.h).
constexpr double kDefaultNormOrder = 6.0;  // Sec. 2.4.1.2: "p = 6 is sufficient"
constexpr double kMaxNormOrder = kMaxCostNormOrder;
// Delta q divides Eq. 2.85-2.89, so no range may be too small for the quotient.
constexpr double kSmallestRange = 1e-6;

// A non-empty list of distinct joint or link numbers, 1 ... n in the file, returned 0-based.
// `absent` says what leaving the field out means ("to guard every link").
std::vector<int> readNumberList(const Field& field, int n, const std::string& what,
                                const std::string& absent) {
  if (field.json().is_array() && field.json().empty())
    field.fail("list at least one " + what + ", or leave the field out " + absent);
  std::vector<int> numbers;
  for (const Field& entry : field.elements(1, static_cast<std::size_t>(n))) {
    const int number = static_cast<int>(entry.integer(1, n)) - 1;  // 1-based in the file
    if (std::find(numbers.begin(), numbers.end(), number) != numbers.end())
      entry.fail(what + " " + std::to_string(number + 1) + " is listed twice");
    numbers.push_back(number);
  }
  return numbers;
}

// A number within the parameter's bound, or its default when the field is absent.
double readTaskNumber(const Field& object, const TaskParameter& parameter) {
  switch (parameter.bound) {
    case ValueBound::Any:
      return optionalNumber(object, parameter.fileField, parameter.defaultValue);
    case ValueBound::NonNegative:
      return optionalNumberAtLeast(object, parameter.fileField, 0.0, parameter.defaultValue);
    case ValueBound::Positive:
      return optionalNumberAbove(object, parameter.fileField, 0.0, parameter.defaultValue);
  }
  return parameter.defaultValue;
}

// One parameter of a task into `task`, as the task catalogue describes it.
void readTaskParameter(const Field& object, const TaskParameter& parameter, int n,
                       ScenarioTask& task) {
  if (parameter.value == TaskValue::Number) {
    taskNumber(task, parameter.field) = readTaskNumber(object, parameter);
    return;
  }
  const auto member = object.optionalMember(parameter.fileField);
  if (parameter.value == TaskValue::Choice) {
    const TaskChoice& fallback = parameter.defaultChoice();
    int value = fallback.value;
    if (member) {
      const NameTable<int> names = choiceNames<int>(parameter);
      value = readChoice(*member, names, std::string(parameter.label) + " rule");
    }
    if (parameter.field == TaskField::CriticalPoint)
      task.criticalPoint = static_cast<CriticalPointRule>(value);
    return;
  }
  if (!member)
    return;  // an empty list: the default of every row
  if (parameter.value == TaskValue::JointList) {
    task.joints = readNumberList(*member, n, "joint", "to hold every joint");
    return;
  }
  // A list with one entry per row: the held joints', or every joint's.
  const int rows = task.joints.empty() ? n : static_cast<int>(task.joints.size());
  const char* entries = task.joints.empty() ? "one per joint" : "one per listed joint";
  taskList(task, parameter.field) =
      parameter.bound == ValueBound::Any
          ? member->vector(rows, entries)
          : member->vectorAtLeast(rows, 0.0, parameter.bound == ValueBound::Positive, entries);
}

}  // namespace

ScenarioTask readTask(const Field& field, int n) {
  field.requireObject();
  ScenarioTask task;
  task.type = readChoice(field.member("type"), scenario_detail::taskTypeNames(), "task type");
  const TaskDescription& description = taskDescription(task.type);
  std::vector<const char*> allowed{"type"};
  for (const TaskParameter& parameter : description.parameters)
    allowed.push_back(parameter.fileField);
  field.allowOnly(allowed);
  // In the file's order, so that the held joints are known before the lists of their rows.
  for (const TaskParameter& parameter : description.parameters)
    readTaskParameter(field, parameter, n, task);
  return task;
}

ScenarioCost readCost(const Field& field, int n) {
  field.requireObject();
  ScenarioCost cost;
  cost.type = readChoice(field.member("type"), scenario_detail::costTypeNames(), "cost type");
  if (cost.type == ScenarioCost::Type::PNorm) {
    field.allowOnly({"type", "p", "centre", "range", "gain", "step_gain"});
    cost.p = optionalNumberAtLeast(field, "p", 1.0, kDefaultNormOrder);
    if (cost.p > kMaxNormOrder)
      field.member("p").fail("must be at most " + formatNumber(kMaxNormOrder) +
                             " (p = 6 already approximates the infinity norm)");
  } else {
    field.allowOnly({"type", "centre", "range", "gain", "step_gain"});
  }
  cost.centre = field.member("centre").vector(n, "one per joint");
  cost.range =
      field.member("range").vectorAtLeast(n, kSmallestRange, /*strict=*/false, "one per joint");
  if (const auto gain = field.optionalMember("gain"))
    cost.gain = gain->vectorAtLeast(n, 0.0, /*strict=*/false, "one per joint");
  cost.stepGain = optionalNumberAtLeast(field, "step_gain", 0.0, cost.stepGain);
  return cost;
}

Obstacle readObstacle(const Field& field, int n) {
  field.allowOnly({"centre", "radius", "body_radius", "velocity", "links"});
  Obstacle obstacle;
  obstacle.centre = field.member("centre").vector(2, "x, y in m");
  const Field radius = field.member("radius");
  obstacle.radius = radius.number();
  if (!(obstacle.radius > 0.0))
    radius.fail("the radius of the surface of influence must be > 0, got " +
                formatNumber(obstacle.radius));
  if (const auto body = field.optionalMember("body_radius")) {
    const double bodyRadius = body->number();
    if (!(bodyRadius > 0.0))
      body->fail("the radius of the obstacle's body must be > 0 m, got " +
                 formatNumber(bodyRadius));
    if (bodyRadius > obstacle.radius)
      body->fail("the body (" + formatNumber(bodyRadius) +
                 " m) must lie inside its surface of influence: at most \"radius\" " +
                 formatNumber(obstacle.radius) + " m");
    obstacle.bodyRadius = bodyRadius;
  }
  if (const auto velocity = field.optionalMember("velocity"))
    obstacle.velocity = velocity->vector(2, "x, y in m/s");
  if (const auto links = field.optionalMember("links"))
    obstacle.links = readNumberList(*links, n, "link", "to guard every link");
  return obstacle;
}

}  // namespace redlab::scenario_detail
