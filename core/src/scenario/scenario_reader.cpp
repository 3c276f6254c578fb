// parseScenario(): JSON text -> validated Scenario. Every check names the field it is about;
// docs/scenario-format.md lists the same rules for people writing files.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"
#include "scenario/scenario_json.h"
#include "scenario/scenario_names.h"

namespace redlab {

namespace {

using scenario_detail::Field;
using scenario_detail::NameTable;
using scenario_detail::printableKey;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Bounds that keep a mistyped or hostile file from asking for absurd work; none is near what a
// planar exercise needs.
constexpr std::size_t kMaxJoints = kMaxArmJoints;
constexpr long long kMaxIntervals = kMaxPlanIntervals;
constexpr std::size_t kMaxObstacles = 64;
constexpr std::size_t kMaxTasks = 16;
// Compare mode draws at most four ghost arms, each in its own colour and dash (two to four
// methods beside the scene's own, the most a slide compares); a fifth would look like the first.
constexpr std::size_t kMaxVariants = 4;
constexpr std::size_t kMaxNameLength = 64;
// A drawn path is simplified to at most 64 points; a file may give more, within reason.
constexpr std::size_t kMaxPathPoints = 1024;
// More cycles than this would make each cycle a handful of steps even at the largest N.
constexpr long long kMaxPathCycles = 10'000;
constexpr double kMaxNormOrder = kMaxCostNormOrder;
// Lower bounds for the two quantities the algorithm divides by (dt = T / N in Eq. 2.69, Delta q
// in Eq. 2.85-2.89), so no quotient overflows.
constexpr double kShortestPeriod = kMinPlanPeriod;
constexpr double kSmallestRange = 1e-6;
// A target counts as out of reach only beyond this margin, so a point exactly at full stretch
// (written with rounded decimals) is still accepted.
constexpr double kReachMargin = 1e-9;

// Defaults of optional fields, as documented in docs/scenario-format.md.
constexpr double kFileOrientationWeight = 1.0;
constexpr double kDefaultW0 = 50.0;             // Example 2.7
constexpr double kFileObstacleWeight = 1000.0;  // Example 2.9's, when a file gives none
constexpr double kDefaultNormOrder = 6.0;       // Sec. 2.4.1.2: "p = 6 is sufficient"

class WarningList {
 public:
  explicit WarningList(std::vector<std::string>& out) : out_(out) {}
  void add(const std::string& field, const std::string& text) {
    out_.push_back(field + ": " + text);
  }

 private:
  std::vector<std::string>& out_;
};

template <typename Value>
Value readChoice(const Field& field, const NameTable<Value>& table, const std::string& what) {
  const std::string key = field.string();
  if (const auto value = scenario_detail::valueOf(table, key))
    return *value;
  field.fail("unknown " + what + " \"" + printableKey(key) + "\"; expected " +
             scenario_detail::keyList(table));
}

double optionalNumber(const Field& object, const char* key, double fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->number() : fallback;
}

double optionalNumberAtLeast(const Field& object, const char* key, double lower, double fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->numberAtLeast(lower) : fallback;
}

double optionalNumberAbove(const Field& object, const char* key, double lower, double fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->numberAbove(lower) : fallback;
}

std::string optionalString(const Field& object, const char* key, const std::string& fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->string() : fallback;
}

int readVersion(const Field& field) {
  const double version = field.number();
  if (version != std::floor(version) || version < 1.0)
    field.fail("must be the whole number " + std::to_string(kScenarioFormatVersion) + ", got " +
               formatNumber(version));
  if (version > kScenarioFormatVersion)
    field.fail("version " + formatNumber(version) + " is newer than this program reads (" +
               std::to_string(kScenarioFormatVersion) + "); update Redundancy Lab");
  return static_cast<int>(version);
}

// The name doubles as the file's stem (findScenario looks it up), so it must be a safe file
// name on every system.
std::string readName(const Field& field) {
  const std::string name = field.string();
  if (name.empty() || name.size() > kMaxNameLength)
    field.fail("must have 1 to " + std::to_string(kMaxNameLength) + " characters");
  const bool safe = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '-' || c == '_';
  });
  if (!safe || name.front() == '.')
    field.fail(
        "use letters, digits, '.', '-' and '_' only, not starting with '.' (the name is "
        "also the file name)");
  return name;
}

// -- arm ----------------------------------------------------------------------------------

JointLimits readLimits(const Field& field, WarningList& warnings) {
  field.allowOnly({"lower", "upper", "buffer"});
  const auto lower = field.optionalMember("lower");
  const auto upper = field.optionalMember("upper");
  if (!lower && !upper)
    field.fail("give lower, upper or both (null or a missing field means no limit on that side)");
  JointLimits limits;
  limits.lower = lower ? lower->number() : -kInfinity;
  limits.upper = upper ? upper->number() : kInfinity;
  if (limits.lower > limits.upper)
    lower->fail("the lower limit " + formatNumber(limits.lower) + " is above the upper limit " +
                formatNumber(limits.upper));
  if (const auto buffer = field.optionalMember("buffer")) {
    limits.buffer = buffer->number();
    if (limits.buffer < 0.0) {
      // Problem 2.6 prints tau_3 = -0.02 m. A buffer is a width measured inward from each
      // limit, so only its magnitude has a meaning.
      limits.buffer = -limits.buffer;
      warnings.add(buffer->path(), "negative buffer " + formatNumber(-limits.buffer) +
                                       " taken as its magnitude " + formatNumber(limits.buffer) +
                                       " (a buffer is a width inside each limit)");
    }
  }
  return limits;
}

Joint readJoint(const Field& field, WarningList& warnings) {
  field.allowOnly({"type", "length", "limits"});
  Joint joint;
  joint.type = readChoice(field.member("type"), scenario_detail::jointTypeNames(), "joint type");
  const Field length = field.member("length");
  joint.length = length.number();
  if (joint.length < 0.0)
    length.fail("a link length cannot be negative, got " + formatNumber(joint.length));
  if (const auto limits = field.optionalMember("limits"))
    joint.limits = readLimits(*limits, warnings);
  return joint;
}

ArmModel readArm(const Field& field, WarningList& warnings) {
  if (field.json().is_string()) {
    const std::string preset = field.string();
    if (auto arm = presetArm(preset))
      return *arm;
    std::string known;
    for (const std::string& name : presetArmNames())
      known += (known.empty() ? "\"" : ", \"") + name + "\"";
    field.fail("unknown preset arm \"" + printableKey(preset) + "\"; known presets: " + known +
               " (or describe the joints in an object)");
  }
  if (!field.json().is_object())
    field.fail("expected a preset name or an object with \"joints\", got " +
               scenario_detail::describeType(field.json()));
  field.allowOnly({"name", "joints"});
  ArmModel arm;
  arm.name = optionalString(field, "name", "");
  for (const Field& joint : field.member("joints").elements(1, kMaxJoints))
    arm.joints.push_back(readJoint(joint, warnings));
  return arm;
}

// An upper bound on |tip| over all postures: revolute links count their length; a prismatic
// link counts the largest |l + q| its limits allow, and makes the reach unbounded when a side
// is unlimited. Revolute limits are not used, so this only rules out targets that no posture
// can reach.
double maximumReach(const ArmModel& arm) {
  double reach = 0.0;
  for (const Joint& joint : arm.joints) {
    if (joint.type == JointType::Revolute) {
      reach += joint.length;
      continue;
    }
    if (!joint.limits || !joint.limits->twoSided())
      return kInfinity;
    reach += std::max(std::abs(joint.length + joint.limits->lower),
                      std::abs(joint.length + joint.limits->upper));
  }
  return reach;
}

// A chain of revolute joints reaches the annulus max(0, 2 l_max - L) <= |x| <= L: the longest
// link cannot fold back further than the others reach.
double minimumReach(const ArmModel& arm) {
  if (arm.revoluteCount() != arm.dof())
    return 0.0;
  double longest = 0.0;
  for (const Joint& joint : arm.joints)
    longest = std::max(longest, joint.length);
  return std::max(0.0, 2.0 * longest - arm.totalLength());
}

// Why `point` is out of the arm's reach (empty: it is within reach).
std::string reachProblem(const ArmModel& arm, const Eigen::Vector2d& point) {
  const double distance = point.norm();
  const double farthest = maximumReach(arm);
  if (distance > farthest + kReachMargin)
    return "the point is " + formatNumber(distance) +
           " m from the base, beyond the arm's reach of " + formatNumber(farthest) +
           " m (link lengths plus the prismatic joints' limits)";
  const double nearest = minimumReach(arm);
  if (distance < nearest - kReachMargin)
    return "the point is " + formatNumber(distance) +
           " m from the base, inside the circle of radius " + formatNumber(nearest) +
           " m that this revolute arm cannot fold into";
  return {};
}

void checkReachable(const Field& targetField, const ArmModel& arm, const Eigen::VectorXd& target) {
  const std::string problem = reachProblem(arm, Eigen::Vector2d(target[0], target[1]));
  if (!problem.empty())
    targetField.fail(problem);
}

// The points of a circle nearest to and farthest from the base, which must both be in reach.
std::pair<Eigen::Vector2d, Eigen::Vector2d> circleExtremes(const Eigen::Vector2d& centre,
                                                           double radius) {
  const double centreDistance = centre.norm();
  const Eigen::Vector2d towards =
      centreDistance > 0.0 ? Eigen::Vector2d(centre / centreDistance) : Eigen::Vector2d::UnitX();
  return {std::abs(centreDistance - radius) * towards, (centreDistance + radius) * towards};
}

// -- trajectory and method ----------------------------------------------------------------

// The shape of the path; what depends on the start x_1 is checked by checkPathStart().
TrajectoryPath readPath(const Field& field, const ArmModel& arm) {
  field.requireObject();
  TrajectoryPath path;
  path.type = readChoice(field.member("type"), scenario_detail::pathTypeNames(), "path type");
  switch (path.type) {
    case PathType::Line:
      field.allowOnly({"type"});
      break;
    case PathType::Polyline: {
      field.allowOnly({"type", "points"});
      const Field points = field.member("points");
      if (points.json().is_array() && points.json().empty())
        points.fail("a polyline needs at least one point after the start x_1 = f(q_1)");
      for (const Field& point : points.elements(1, kMaxPathPoints, "[x, y] in m")) {
        const Eigen::VectorXd p = point.vector(2, "x, y in m");
        checkReachable(point, arm, p);
        path.points.emplace_back(p[0], p[1]);
      }
      break;
    }
    case PathType::Circle: {
      field.allowOnly({"type", "centre", "cycles", "direction"});
      const Eigen::VectorXd centre = field.member("centre").vector(2, "x, y in m");
      path.centre = Eigen::Vector2d(centre[0], centre[1]);
      if (const auto cycles = field.optionalMember("cycles"))
        path.cycles = static_cast<int>(cycles->integer(1, kMaxPathCycles));
      if (const auto direction = field.optionalMember("direction"))
        path.direction =
            readChoice(*direction, scenario_detail::circleDirectionNames(), "direction");
      break;
    }
  }
  return path;
}

// The checks of a path that need the start x_1 = f(q_1) and the plan's N; sets the plan's
// target to the path's end point, which the reports show.
void checkPathStart(const Field& root, Scenario& scenario, WarningList& warnings) {
  TrajectoryPlan& plan = scenario.plan;
  const ArmModel& arm = scenario.problem.model;
  const Field path = root.member("path");
  if (scenario.problem.space != TaskSpace::Position)
    path.fail("a polyline or circle needs \"task_space\": \"position\" (m = 2)");
  const std::string modelProblem = validateArmModel(arm);
  if (!modelProblem.empty())
    root.member("arm").fail(modelProblem);
  const Eigen::Vector2d start =
      forwardKinematics(arm, plan.initialPosture, TaskSpace::Position).head<2>();
  if (const auto issue = findPathIssue(plan.path, start, plan.intervals))
    throw ScenarioError(scenario.source, issue->field, issue->problem);
  const PathReference reference(plan.path, start, plan.period);
  if (plan.path.type == PathType::Circle) {
    // The circle's farthest and nearest points from the base must be within reach.
    const auto [nearest, farthest] =
        circleExtremes(plan.path.centre, (start - plan.path.centre).norm());
    const Field centre = path.member("centre");
    checkReachable(centre, arm, Eigen::VectorXd(farthest));
    checkReachable(centre, arm, Eigen::VectorXd(nearest));
  }
  plan.target = reference.end();
  // Euler multiplies the tracking error by 1 - K_p dt at every step, so from K_p dt = 2 on it
  // grows instead of decaying.
  const double gainStep = plan.pathGain * plan.period / plan.intervals;
  if (gainStep >= 2.0)
    warnings.add("trajectory.path_gain",
                 "K_p dt = " + formatNumber(gainStep) +
                     " is 2 or more: with Euler the path error grows from step to step; raise "
                     "trajectory.intervals or lower path_gain");
}

void readTrajectory(const Field& field, TrajectoryPlan& plan, WarningList& warnings) {
  field.allowOnly(
      {"period", "intervals", "deceleration", "integrator", "reach_tolerance", "path_gain"});
  const bool line = plan.path.type == PathType::Line;
  if (const auto period = field.optionalMember("period")) {
    plan.period = period->numberAbove(0.0);
    if (plan.period < kShortestPeriod)
      period->fail("must be at least " + formatNumber(kShortestPeriod) + " s, got " +
                   formatNumber(plan.period));
  }
  if (const auto intervals = field.optionalMember("intervals"))
    plan.intervals = static_cast<int>(intervals->integer(1, kMaxIntervals));
  plan.deceleration = optionalNumberAbove(field, "deceleration", 0.0, plan.deceleration);
  // Eq. 2.69 overshoots from the first step and diverges for alpha > N (checkPlan(), and
  // docs/methods.md, "The deceleration alpha").
  if (line && plan.deceleration > plan.intervals) {
    const Field where = field.optionalMember("deceleration") ? *field.optionalMember("deceleration")
                                                             : *field.optionalMember("intervals");
    where.fail("alpha = " + formatNumber(plan.deceleration) +
               " must be at most N = " + std::to_string(plan.intervals) +
               " (a larger alpha overshoots the target and the run diverges)");
  }
  if (line && plan.deceleration < 1.0)
    warnings.add(field.memberPath("deceleration"),
                 "alpha < 1 covers only part of the remaining distance at every step, so the "
                 "run ends short of the target (the book asks for alpha > 1)");
  if (const auto integrator = field.optionalMember("integrator"))
    plan.integrator = readChoice(*integrator, scenario_detail::integratorNames(), "integrator");
  plan.reachTolerance = optionalNumberAtLeast(field, "reach_tolerance", 0.0, plan.reachTolerance);
  if (const auto gain = field.optionalMember("path_gain")) {
    plan.pathGain = gain->numberAbove(0.0);
    if (plan.pathGain > kMaxPathGain)
      gain->fail("must be at most 1e6 (1/s), got " + formatNumber(plan.pathGain));
  }
}

std::string methodKeys() {
  std::string list;
  for (const MethodInfo& info : methodCatalogue())
    list += (list.empty() ? "\"" : ", \"") + std::string(info.key) + "\"";
  return list;
}

ResolverSettings readMethod(const Field& field, int n, int m) {
  field.allowOnly({"name", "lambda", "null_space_lambda", "rank_tolerance", "main_weights",
                   "damping_weights", "gamma_max", "qdot_max"});
  ResolverSettings settings;
  const Field name = field.member("name");
  const auto method = methodFromKey(name.string());
  if (!method)
    name.fail("unknown method \"" + printableKey(name.string()) + "\"; expected one of " +
              methodKeys());
  settings.method = *method;
  // The task-priority methods keep their own lambda, whose default (0) differs from dls's.
  if (methodInfo(settings.method).reads(ParameterField::PriorityLambda))
    settings.priorityLambda = optionalNumberAtLeast(field, "lambda", 0.0, settings.priorityLambda);
  else
    settings.lambda = optionalNumberAtLeast(field, "lambda", 0.0, settings.lambda);
  settings.gammaMax = optionalNumberAbove(field, "gamma_max", 0.0, settings.gammaMax);
  if (const auto bounds = field.optionalMember("qdot_max"))
    settings.rateBounds = bounds->vectorAtLeast(n, 0.0, /*strict=*/true, "one per joint");
  settings.nullSpaceLambda =
      optionalNumberAtLeast(field, "null_space_lambda", 0.0, settings.nullSpaceLambda);
  settings.rankTolerance =
      optionalNumberAtLeast(field, "rank_tolerance", 0.0, settings.rankTolerance);
  if (const auto weights = field.optionalMember("main_weights"))
    settings.mainWeights =
        weights->vectorAtLeast(m, 0.0, /*strict=*/true, "one per task coordinate");
  if (const auto weights = field.optionalMember("damping_weights"))
    settings.dampingWeights = weights->vectorAtLeast(n, 0.0, /*strict=*/false, "one per joint");
  return settings;
}

// -- tasks, cost, obstacles ---------------------------------------------------------------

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

// -- checks across sections ---------------------------------------------------------------

int taskRows(const ScenarioTask& task, int n, std::size_t obstacleCount) {
  switch (task.type) {
    case ScenarioTask::Type::Orientation:
      return 1;
    case ScenarioTask::Type::JointPositions:
      return task.joints.empty() ? n : static_cast<int>(task.joints.size());
    case ScenarioTask::Type::JointLimits:
      return n;
    case ScenarioTask::Type::Obstacles:
      return static_cast<int>(obstacleCount) * n;
  }
  return 0;
}

bool usesTasks(Method method) {
  return methodInfo(method).usesTasks;
}

void checkTasksAgainstMethod(const Field& root, const Scenario& scenario, int n, int m,
                             WarningList& warnings) {
  const Method method = scenario.problem.settings.method;
  const std::string methodKey = methodInfo(method).key;
  const std::string tasksPath = root.memberPath("tasks");
  if (!scenario.tasks.empty() && !usesTasks(method))
    warnings.add(tasksPath, "method \"" + methodKey +
                                "\" does not use additional tasks; they are only evaluated "
                                "(their error is reported)");
  if (method != Method::Augmented)
    return;
  int rows = 0;
  bool partTime = false;
  for (const ScenarioTask& task : scenario.tasks) {
    rows += taskRows(task, n, scenario.obstacles.size());
    partTime = partTime || task.type == ScenarioTask::Type::JointLimits ||
               task.type == ScenarioTask::Type::Obstacles;
  }
  if (n - m < 0 || rows != n - m)
    throw ScenarioError(scenario.source, tasksPath,
                        "the augmented method needs exactly n - m = " + std::to_string(n - m) +
                            " task rows (Eq. 2.36), these tasks have " + std::to_string(rows));
  if (partTime)
    warnings.add(tasksPath,
                 "part-time tasks (joint_limits, obstacles) have zero rows while "
                 "inactive, which makes the augmented Jacobian singular");
}

void crossCheck(const Field& root, const Scenario& scenario, int n, int m, WarningList& warnings) {
  const ArmModel& arm = scenario.problem.model;
  if (n <= m)
    warnings.add(root.memberPath("arm"), "the arm has " + std::to_string(n) +
                                             " joints for a task of dimension " +
                                             std::to_string(m) + ", so it is not redundant");
  for (int i = 0; i < n; ++i) {
    const auto& limits = arm.joints[static_cast<std::size_t>(i)].limits;
    const double q = scenario.plan.initialPosture[i];
    if (limits && (q < limits->lower || q > limits->upper))
      warnings.add(root.memberPath("initial_posture") + "[" + std::to_string(i) + "]",
                   "joint " + std::to_string(i + 1) + " starts outside its limits");
  }
  bool hasObstacleTask = false;
  for (std::size_t i = 0; i < scenario.tasks.size(); ++i) {
    const ScenarioTask& task = scenario.tasks[i];
    const std::string path = root.memberPath("tasks") + "[" + std::to_string(i) + "]";
    if (task.type == ScenarioTask::Type::Obstacles) {
      hasObstacleTask = true;
      if (scenario.obstacles.empty())
        throw ScenarioError(scenario.source, path,
                            "the obstacles task needs at least one entry in \"obstacles\"");
    }
    if (task.type == ScenarioTask::Type::JointLimits &&
        std::none_of(arm.joints.begin(), arm.joints.end(),
                     [](const Joint& joint) { return joint.limits.has_value(); }))
      warnings.add(path, "no joint has limits, so this task never becomes active");
  }
  if (!scenario.obstacles.empty() && !hasObstacleTask)
    warnings.add(root.memberPath("obstacles"),
                 "there is no \"obstacles\" task, so the arm does not avoid them");
  if (scenario.cost && scenario.problem.settings.method != Method::NullSpace)
    warnings.add(root.memberPath("cost"), "only the \"nullspace\" method uses a cost");
  checkTasksAgainstMethod(root, scenario, n, m, warnings);
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& sourceName) {
  const scenario_detail::Json document = scenario_detail::parseDocument(text, sourceName);
  const Field root(document, "", sourceName);
  if (!document.is_object())
    root.fail("a scenario is a JSON object, got " + scenario_detail::describeType(document));
  root.allowOnly({"version", "name", "title", "description", "arm", "task_space", "initial_posture",
                  "target", "path", "trajectory", "velocity", "method", "tasks", "cost",
                  "obstacles", "compare"});
  readVersion(root.member("version"));

  Scenario scenario;
  scenario.source = sourceName;
  WarningList warnings(scenario.warnings);
  scenario.name = readName(root.member("name"));
  scenario.title = optionalString(root, "title", scenario.name);
  scenario.description = optionalString(root, "description", "");

  RedundancyProblem& problem = scenario.problem;
  if (const auto space = root.optionalMember("task_space"))
    problem.space = readChoice(*space, scenario_detail::taskSpaceNames(), "task space");
  problem.model = readArm(root.member("arm"), warnings);
  const int n = problem.model.dof();
  const int m = taskDimension(problem.space);

  TrajectoryPlan& plan = scenario.plan;
  plan.initialPosture = root.member("initial_posture").vector(n, "one per joint");
  if (const auto path = root.optionalMember("path"))
    plan.path = readPath(*path, problem.model);
  if (plan.path.type == PathType::Line) {
    const Field target = root.member("target");
    plan.target =
        target.vector(m, m == 2 ? "x1, x2 in m" : "x1, x2 in m and the orientation in rad");
    checkReachable(target, problem.model, plan.target);
  } else if (root.optionalMember("target")) {
    warnings.add("target", "ignored: a run along the path ends at the path's end point");
  }
  if (const auto trajectory = root.optionalMember("trajectory"))
    readTrajectory(*trajectory, plan, warnings);
  if (plan.path.type != PathType::Line)
    checkPathStart(root, scenario, warnings);

  if (const auto velocity = root.optionalMember("velocity")) {
    velocity->allowOnly({"task_rate", "secondary"});
    VelocityExercise exercise;
    exercise.taskRate = velocity->member("task_rate").vector(m, "one per task coordinate");
    if (const auto secondary = velocity->optionalMember("secondary"))
      exercise.secondary = secondary->vector(n, "one per joint");
    scenario.velocity = std::move(exercise);
  }

  problem.settings = readMethod(root.member("method"), n, m);
  if (const auto obstacles = root.optionalMember("obstacles"))
    for (const Field& obstacle : obstacles->elements(0, kMaxObstacles))
      scenario.obstacles.push_back(readObstacle(obstacle, n));
  if (const auto tasks = root.optionalMember("tasks"))
    for (const Field& task : tasks->elements(0, kMaxTasks))
      scenario.tasks.push_back(readTask(task, n));
  if (const auto cost = root.optionalMember("cost"))
    scenario.cost = readCost(*cost, n);

  if (const auto compare = root.optionalMember("compare"))
    for (const Field& entry : compare->elements(0, kMaxVariants)) {
      entry.allowOnly({"label", "method", "tasks", "cost"});
      ScenarioVariant variant;
      variant.settings = readMethod(entry.member("method"), n, m);
      variant.label = optionalString(entry, "label", methodInfo(variant.settings.method).key);
      if (const auto tasks = entry.optionalMember("tasks")) {
        variant.tasks.emplace();
        for (const Field& task : tasks->elements(0, kMaxTasks))
          variant.tasks->push_back(readTask(task, n));
      }
      if (const auto cost = entry.optionalMember("cost")) {
        // "none" removes the scenario's cost for this variant; an object replaces it.
        variant.replacesCost = true;
        if (cost->json().is_string()) {
          if (cost->string() != "none")
            cost->fail("a variant's cost is an object or \"none\"");
        } else {
          variant.cost = readCost(*cost, n);
        }
      }
      scenario.variants.push_back(std::move(variant));
    }

  crossCheck(root, scenario, n, m, warnings);
  rebuildScenarioProblem(scenario);
  return scenario;
}

std::optional<PathIssue> findScenarioPathIssue(const Scenario& scenario, const TrajectoryPath& path,
                                               const Eigen::VectorXd& posture) {
  if (path.type == PathType::Line)
    return std::nullopt;
  const ArmModel& arm = scenario.problem.model;
  if (scenario.problem.space != TaskSpace::Position)
    return PathIssue{"path",
                     "a polyline or circle needs the position task alone (m = 2): "
                     "switch the orientation task off"};
  if (path.points.size() > kMaxPathPoints)
    return PathIssue{"path.points", "at most " + std::to_string(kMaxPathPoints) + " points"};
  for (std::size_t i = 0; path.type == PathType::Polyline && i < path.points.size(); ++i) {
    const std::string problem = reachProblem(arm, path.points[i]);
    if (!problem.empty())
      return PathIssue{"path.points[" + std::to_string(i) + "]", problem};
  }
  if (path.type == PathType::Circle && (path.cycles < 1 || path.cycles > kMaxPathCycles))
    return PathIssue{"path.cycles",
                     "must be a whole number from 1 to " + std::to_string(kMaxPathCycles)};
  const Eigen::Vector2d start = forwardKinematics(arm, posture, TaskSpace::Position).head<2>();
  if (auto issue = findPathIssue(path, start, scenario.plan.intervals))
    return issue;
  if (path.type == PathType::Circle) {
    const auto [nearest, farthest] = circleExtremes(path.centre, (start - path.centre).norm());
    for (const Eigen::Vector2d& point : {farthest, nearest}) {
      const std::string problem = reachProblem(arm, point);
      if (!problem.empty())
        return PathIssue{"path.centre", "the circle leaves the reach: " + problem};
    }
  }
  return std::nullopt;
}

}  // namespace redlab
