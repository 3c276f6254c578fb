#include "redlab/session/lab_defaults.h"

#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"

namespace redlab {
namespace {

// The p-norm cost's range for a joint without two-sided limits: wide enough that its gradient
// is negligible, so only limited joints are pushed toward the middle of their range.
constexpr double kUnlimitedCostRange = 1e3;

}  // namespace

Scenario defaultLabScenario() {
  Scenario scenario;
  scenario.name = "live-prr";
  scenario.title = "PRR arm of Example 2.1, live";
  scenario.description =
      "The PRR arm of Example 2.1 under configuration control: the end-effector follows the "
      "target, joint-limit avoidance (Eq. 2.74-2.77) keeps the joints out of their buffers and "
      "obstacle avoidance (Eq. 2.105-2.110) keeps the links outside the obstacle's surface of "
      "influence.";
  ArmModel model = prrArm();
  model.name = "PRR";
  model.joints[0].limits = JointLimits{-0.3, 0.8, 0.05};
  model.joints[1].limits = JointLimits{-kPi / 2, kPi / 2, 0.2};
  model.joints[2].limits = JointLimits{-2.6, 2.6, 0.3};
  scenario.problem.model = model;
  scenario.problem.space = TaskSpace::Position;
  scenario.problem.settings.method = Method::ConfigurationControl;
  scenario.problem.settings.mainWeights = Eigen::Vector2d::Ones();
  scenario.problem.settings.dampingWeights = Eigen::Vector3d::Constant(kDefaultDampingWeight);
  scenario.plan.initialPosture = Eigen::Vector3d(0.25, kPi / 12, kPi / 3);
  // The arm starts at rest on its target; the hint invites the user to drag it.
  scenario.plan.target =
      forwardKinematics(model, scenario.plan.initialPosture, TaskSpace::Position);
  scenario.plan.period = 10.0;
  scenario.plan.intervals = 1000;
  scenario.plan.deceleration = 3.0;
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(1.2, 0.25);
  obstacle.radius = 0.12;
  scenario.obstacles.push_back(obstacle);
  // The book's weights (Examples 2.7, 2.9), with the app's recovery gains.
  ScenarioTask limits = defaultTask(TaskType::JointLimits);
  limits.recoveryGain = kLabRecoveryGain;
  ScenarioTask avoid = defaultTask(TaskType::Obstacles);
  avoid.recoveryGain = kLabRecoveryGain;
  scenario.tasks = {limits, avoid};
  rebuildScenarioProblem(scenario);
  return scenario;
}

CollisionCheckOptions labCollisionOptions() {
  CollisionCheckOptions options;
  options.linkThickness = kLabLinkThickness;
  options.shape = LinkShape::Capsule;
  options.obstacleDisc = ObstacleDisc::Body;
  return options;
}

ScenarioCost costFromLimits(const ArmModel& model, double p, double stepGain) {
  const int n = model.dof();
  ScenarioCost cost;
  cost.type = ScenarioCost::Type::PNorm;
  cost.p = p;
  cost.centre = Eigen::VectorXd::Zero(n);
  cost.range = Eigen::VectorXd::Constant(n, kUnlimitedCostRange);
  cost.gain = Eigen::VectorXd::Ones(n);
  cost.stepGain = stepGain;
  for (int i = 0; i < n; ++i) {
    const std::optional<JointLimits>& limits = model.joints[i].limits;
    if (limits && limits->twoSided() && limits->range() > 0.0) {
      cost.centre[i] = limits->centre();
      cost.range[i] = limits->range();
    }
  }
  return cost;
}

namespace {

bool sameEntries(const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  return u.size() == v.size() && (u.size() == 0 || u == v);
}

}  // namespace

bool costFollowsLimits(const ScenarioCost& cost, const ArmModel& model) {
  if (cost.type != ScenarioCost::Type::PNorm)
    return false;
  const ScenarioCost derived = costFromLimits(model, cost.p, cost.stepGain);
  return cost.p == derived.p && sameEntries(cost.centre, derived.centre) &&
         sameEntries(cost.range, derived.range) && sameEntries(cost.gain, derived.gain) &&
         cost.stepGain == derived.stepGain;
}

}  // namespace redlab
