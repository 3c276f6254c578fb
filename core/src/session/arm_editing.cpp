#include "redlab/session/arm_editing.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

Joint revolute(double length, double lower, double upper, double buffer) {
  return Joint{JointType::Revolute, length, JointLimits{lower, upper, buffer}};
}

// The preset's posture and the target as the tip at a second posture, so that the target is
// reachable by construction.
ArmPreset makePreset(std::string key, std::string title, ArmModel arm, Eigen::VectorXd posture,
                     const Eigen::VectorXd& goalPosture) {
  arm.name = key;
  const Eigen::Vector2d target = forwardKinematics(arm, goalPosture, TaskSpace::Position);
  return ArmPreset{std::move(key), std::move(title), std::move(arm), std::move(posture), target};
}

std::vector<ArmPreset> buildPresets() {
  std::vector<ArmPreset> presets;
  ArmModel prr = prrArm();
  prr.joints[0].limits = JointLimits{-0.5, 1.0, 0.05};
  prr.joints[1].limits = JointLimits{-kPi / 2, kPi / 2, 0.2};
  prr.joints[2].limits = JointLimits{-2.6, 2.6, 0.3};
  presets.push_back(makePreset("PRR", "PRR arm of Example 2.1", prr,
                               Eigen::Vector3d(0.25, kPi / 12, kPi / 3),
                               Eigen::Vector3d(0.6, -0.2, 0.9)));
  ArmModel rrp = rrpArm();
  rrp.joints[0].limits = JointLimits{-kPi, kPi, 0.2};
  rrp.joints[1].limits = JointLimits{-2.6, 2.6, 0.3};
  rrp.joints[2].limits = JointLimits{-0.4, 0.4, 0.05};
  presets.push_back(makePreset("RRP", "RRP arm of Problem 2.1", rrp,
                               Eigen::Vector3d(kPi / 6, kPi / 3, 0.0),
                               Eigen::Vector3d(0.1, 1.2, 0.2)));
  ArmModel threeR;
  threeR.joints = {revolute(0.5, -kPi, kPi, 0.2), revolute(0.4, -2.6, 2.6, 0.3),
                   revolute(0.3, -2.6, 2.6, 0.3)};
  presets.push_back(makePreset("3R", "3R arm", threeR, Eigen::Vector3d(0.3, 0.6, 0.6),
                               Eigen::Vector3d(-0.2, 1.0, 0.8)));
  ArmModel fourR;
  fourR.joints = {revolute(0.4, -kPi, kPi, 0.2), revolute(0.35, -2.4, 2.4, 0.3),
                  revolute(0.3, -2.4, 2.4, 0.3), revolute(0.25, -2.4, 2.4, 0.3)};
  presets.push_back(makePreset("4R", "4R arm", fourR, Eigen::Vector4d(0.2, 0.4, 0.4, 0.4),
                               Eigen::Vector4d(-0.3, 0.9, 0.6, 0.5)));
  ArmModel snake;
  for (int i = 0; i < 7; ++i)
    snake.joints.push_back(revolute(0.2, -2.0, 2.0, 0.25));
  snake.joints[0].limits = JointLimits{-kPi, kPi, 0.2};
  Eigen::VectorXd start = Eigen::VectorXd::Constant(7, 0.25);
  start[0] = 0.0;
  Eigen::VectorXd goal = Eigen::VectorXd::Constant(7, 0.45);
  goal[0] = -0.4;
  presets.push_back(makePreset("7R", "7R snake, equal links", snake, start, goal));
  return presets;
}

// `v` with n entries: the first ones kept, `fill` for new ones. An empty vector stands for the
// default of every entry and stays empty.
Eigen::VectorXd resized(const Eigen::VectorXd& v, int n, double fill) {
  if (v.size() == 0)
    return v;
  Eigen::VectorXd out = Eigen::VectorXd::Constant(n, fill);
  const Eigen::Index keep = std::min<Eigen::Index>(n, v.size());
  out.head(keep) = v.head(keep);
  return out;
}

void fitSettings(ResolverSettings& settings, int n) {
  settings.dampingWeights = resized(settings.dampingWeights, n, kDefaultDampingWeight);
  settings.rateBounds = resized(settings.rateBounds, n, kDefaultRateBound);
}

// The rows of a joint-position task that holds chosen joints: those that still exist, with
// their rate and weight. A task left without a joint holds the last one (an empty list would
// mean every joint).
void keepExistingJoints(ScenarioTask& task, int n) {
  std::vector<int> joints;
  std::vector<double> rates;
  std::vector<double> weights;
  for (std::size_t row = 0; row < task.joints.size(); ++row) {
    if (task.joints[row] >= n)
      continue;
    joints.push_back(task.joints[row]);
    if (task.rates.size() > 0)
      rates.push_back(task.rates[static_cast<Eigen::Index>(row)]);
    if (task.weights.size() > 0)
      weights.push_back(task.weights[static_cast<Eigen::Index>(row)]);
  }
  if (joints.empty()) {
    joints.push_back(n - 1);
    if (task.rates.size() > 0)
      rates.push_back(0.0);
    if (task.weights.size() > 0)
      weights.push_back(1.0);
  }
  task.joints = joints;
  if (task.rates.size() > 0)
    task.rates = Eigen::Map<const Eigen::VectorXd>(rates.data(), Eigen::Index(rates.size()));
  if (task.weights.size() > 0)
    task.weights = Eigen::Map<const Eigen::VectorXd>(weights.data(), Eigen::Index(weights.size()));
}

void fitTasks(std::vector<ScenarioTask>& tasks, int n) {
  for (ScenarioTask& task : tasks) {
    if (task.type != ScenarioTask::Type::JointPositions)
      continue;
    if (!task.joints.empty()) {
      keepExistingJoints(task, n);
      continue;
    }
    task.rates = resized(task.rates, n, 0.0);
    task.weights = resized(task.weights, n, 1.0);
  }
}

// A cost derived from the limits is derived again; one with its own numbers keeps them for
// the joints that remain, and a new joint gets the range the derived cost gives a joint
// without limits (costFromLimits()), so that it barely pulls.
void fitCost(std::optional<ScenarioCost>& cost, const ArmModel& from, const ArmModel& to) {
  if (!cost)
    return;
  if (costFollowsLimits(*cost, from)) {
    cost = costFromLimits(to, cost->p, cost->stepGain);
    return;
  }
  const ScenarioCost derived = costFromLimits(to, cost->p, cost->stepGain);
  const int n = to.dof();
  const Eigen::Index kept = std::min<Eigen::Index>(n, cost->centre.size());
  Eigen::VectorXd centre = derived.centre;
  Eigen::VectorXd range = derived.range;
  centre.head(kept) = cost->centre.head(kept);
  range.head(kept) = cost->range.head(std::min<Eigen::Index>(kept, cost->range.size()));
  cost->centre = centre;
  cost->range = range;
  cost->gain = resized(cost->gain, n, 1.0);
}

// Link lengths closer than this (m) are the same: a scenario file's 0.5 is the preset's.
constexpr double kSameLength = 1e-9;

bool sameGeometry(const ArmModel& a, const ArmModel& b) {
  if (a.dof() != b.dof())
    return false;
  for (int i = 0; i < a.dof(); ++i)
    if (a.joints[i].type != b.joints[i].type ||
        !(std::abs(a.joints[i].length - b.joints[i].length) <= kSameLength))
      return false;
  return true;
}

const char* typeLetter(JointType type) {
  return type == JointType::Revolute ? "R" : "P";
}

const char* unitOf(JointType type) {
  return type == JointType::Revolute ? "rad" : "m";
}

std::string lowerCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

const std::vector<ArmPreset>& armPresets() {
  static const std::vector<ArmPreset> presets = buildPresets();
  return presets;
}

const ArmPreset* matchingPreset(const ArmModel& arm) {
  for (const ArmPreset& preset : armPresets())
    if (sameGeometry(preset.arm, arm))
      return &preset;
  return nullptr;
}

JointLimits defaultJointLimits(JointType type) {
  if (type == JointType::Prismatic)
    return JointLimits{-0.5, 0.5, 0.05};
  return JointLimits{-2.0, 2.0, 0.2};
}

JointTypeChange changeJointType(const ArmModel& arm, const Eigen::VectorXd& q, int joint,
                                JointType type) {
  if (joint < 0 || joint >= arm.dof())
    throw std::out_of_range("joint " + std::to_string(joint + 1) + ": the arm has " +
                            std::to_string(arm.dof()) + " joints");
  if (q.size() != arm.dof())
    throw std::out_of_range("q has " + std::to_string(q.size()) + " entries for " +
                            std::to_string(arm.dof()) + " joints");
  JointTypeChange change{arm, q, {}};
  if (arm.joints[joint].type == type)
    return change;
  Joint& changed = change.arm.joints[joint];
  changed.type = type;
  changed.limits = defaultJointLimits(type);
  change.posture = postureForArm(q, change.arm);
  const std::string name = "q" + std::to_string(joint + 1);
  const std::string unit = unitOf(type);
  change.note = name + " is now " + typeLetter(type) + ": its limits are reset to " +
                formatNumber(changed.limits->lower) + " to " + formatNumber(changed.limits->upper) +
                " " + unit + " (buffer " + formatNumber(changed.limits->buffer) + " " + unit +
                "), the defaults for " + typeLetter(type);
  if (change.posture[joint] != q[joint])
    change.note += "; " + name + " = " + formatNumber(q[joint]) + " is clamped to " +
                   formatNumber(change.posture[joint]) + " " + unit;
  return change;
}

Scenario newScenario(const ArmPreset& preset) {
  Scenario scenario;
  scenario.name = "new-" + lowerCase(preset.key);
  scenario.title = preset.title + ", new scene";
  scenario.description =
      "A new scene on the " + preset.title +
      ": drag the target, change the arm in the Arm tab, add obstacles, then plan a run.";
  scenario.problem.model = preset.arm;
  scenario.problem.space = TaskSpace::Position;
  scenario.problem.settings.method = Method::DampedLeastSquares;
  scenario.problem.settings.lambda = 0.1;
  scenario.plan.initialPosture = preset.posture;
  scenario.plan.target = preset.target;
  scenario.plan.period = 10.0;
  scenario.plan.intervals = 1000;
  scenario.plan.deceleration = 2.0;
  scenario.plan.integrator = Integrator::Euler;
  rebuildScenarioProblem(scenario);
  return scenario;
}

Eigen::VectorXd postureForArm(const Eigen::VectorXd& q, const ArmModel& arm) {
  const int n = arm.dof();
  Eigen::VectorXd fitted(n);
  for (int i = 0; i < n; ++i) {
    const std::optional<JointLimits>& limits = arm.joints[i].limits;
    double value = i < q.size() ? q[i] : 0.0;
    if (limits) {
      if (i >= q.size() && limits->twoSided() && (value < limits->lower || value > limits->upper))
        value = limits->centre();
      value = std::clamp(value, limits->lower, limits->upper);
    }
    fitted[i] = value;
  }
  return fitted;
}

Scenario scenarioWithArm(const Scenario& scenario, const ArmModel& arm) {
  const std::string problem = validateArmModel(arm);
  if (!problem.empty())
    throw std::invalid_argument(problem);
  if (arm.dof() > kMaxArmJoints)
    throw std::invalid_argument("the arm has " + std::to_string(arm.dof()) + " joints, at most " +
                                std::to_string(kMaxArmJoints) + " are allowed");
  const int n = arm.dof();
  const ArmModel& before = scenario.problem.model;
  Scenario adapted = scenario;
  adapted.problem.model = arm;
  adapted.plan.initialPosture = postureForArm(scenario.plan.initialPosture, arm);
  fitSettings(adapted.problem.settings, n);
  fitTasks(adapted.tasks, n);
  fitCost(adapted.cost, before, arm);
  if (adapted.velocity)
    adapted.velocity->secondary = resized(adapted.velocity->secondary, n, 0.0);
  for (ScenarioVariant& variant : adapted.variants) {
    fitSettings(variant.settings, n);
    if (variant.tasks)
      fitTasks(*variant.tasks, n);
    fitCost(variant.cost, before, arm);
  }
  for (Obstacle& obstacle : adapted.obstacles) {
    if (obstacle.links.empty())
      continue;  // it guards every link, whatever their number
    std::vector<int>& links = obstacle.links;
    links.erase(std::remove_if(links.begin(), links.end(), [n](int link) { return link >= n; }),
                links.end());
    // An obstacle that guarded only links that are gone guards the last link, rather than
    // falling back to every link, which an empty list means.
    if (links.empty())
      links.push_back(n - 1);
  }
  rebuildScenarioProblem(adapted);
  return adapted;
}

}  // namespace redlab
