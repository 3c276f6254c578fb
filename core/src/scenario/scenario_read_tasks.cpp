// The "tasks", "cost" and "obstacles" sections of a scenario file (docs/scenario-format.md).

#include <algorithm>
#include <string>
#include <vector>

#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {
namespace {

// Defaults of optional fields, as documented in docs/scenario-format.md.
constexpr double kFileOrientationWeight = 1.0;
constexpr double kDefaultW0 = 50.0;             // Example 2.7
constexpr double kFileObstacleWeight = 1000.0;  // Example 2.9's, when a file gives none
constexpr double kDefaultNormOrder = 6.0;       // Sec. 2.4.1.2: "p = 6 is sufficient"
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

}  // namespace

ScenarioTask readTask(const Field& field, int n) {
  field.requireObject();
  ScenarioTask task;
  task.type = readChoice(field.member("type"), scenario_detail::taskTypeNames(), "task type");
  switch (task.type) {
    case ScenarioTask::Type::Orientation:
      field.allowOnly({"type", "rate", "weight"});
      task.rate = optionalNumber(field, "rate", 0.0);
      task.weight = optionalNumberAtLeast(field, "weight", 0.0, kFileOrientationWeight);
      break;
    case ScenarioTask::Type::JointPositions: {
      field.allowOnly({"type", "joints", "rates", "weights"});
      if (const auto joints = field.optionalMember("joints"))
        task.joints = readNumberList(*joints, n, "joint", "to hold every joint");
      const int rows = task.joints.empty() ? n : static_cast<int>(task.joints.size());
      const char* entries = task.joints.empty() ? "one per joint" : "one per listed joint";
      if (const auto rates = field.optionalMember("rates"))
        task.rates = rates->vector(rows, entries);
      if (const auto weights = field.optionalMember("weights"))
        task.weights = weights->vectorAtLeast(rows, 0.0, /*strict=*/false, entries);
      break;
    }
    case ScenarioTask::Type::JointLimits:
      field.allowOnly({"type", "w0", "recovery_gain"});
      task.w0 = optionalNumberAbove(field, "w0", 0.0, kDefaultW0);
      task.recoveryGain = optionalNumberAtLeast(field, "recovery_gain", 0.0, 0.0);
      break;
    case ScenarioTask::Type::Obstacles:
      field.allowOnly({"type", "weight", "critical_point", "recovery_gain"});
      task.weight = optionalNumberAbove(field, "weight", 0.0, kFileObstacleWeight);
      task.recoveryGain = optionalNumberAtLeast(field, "recovery_gain", 0.0, 0.0);
      if (const auto rule = field.optionalMember("critical_point"))
        task.criticalPoint =
            readChoice(*rule, scenario_detail::criticalPointNames(), "critical point rule");
      break;
  }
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
