#include "redlab/session/scene_editor.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "redlab/kinematics/arm_reach.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/task_description.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/motion/path_gain_stability.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/session/arm_editing.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

ScenarioTask::Type taskType(SessionTask task) {
  switch (task) {
    case SessionTask::Orientation:
      return ScenarioTask::Type::Orientation;
    case SessionTask::JointLimits:
      return ScenarioTask::Type::JointLimits;
    case SessionTask::Obstacles:
      return ScenarioTask::Type::Obstacles;
  }
  return ScenarioTask::Type::Orientation;
}

// The parameter the app's weight field of `task` edits: W_c, or W_0 of the joint limits.
const TaskParameter& weightParameter(SessionTask task) {
  const TaskType type = taskType(task);
  return taskParameter(type, type == TaskType::JointLimits ? TaskField::W0 : TaskField::Weight);
}

// The scenario's task of that type (a scenario has at most one of each switchable kind).
template <typename ScenarioT>
auto findTask(ScenarioT& scenario, ScenarioTask::Type type) -> decltype(&scenario.tasks[0]) {
  for (auto& task : scenario.tasks)
    if (task.type == type)
      return &task;
  return nullptr;
}

bool anyTwoSidedLimit(const ArmModel& model) {
  for (const Joint& joint : model.joints)
    if (joint.limits && joint.limits->twoSided())
      return true;
  return false;
}

bool costFollowsLimits(const Scenario& scenario) {
  return scenario.cost && costFollowsLimits(*scenario.cost, scenario.problem.model);
}

std::string obstacleField(int index) {
  return "obstacle O" + std::to_string(index + 1);
}

// Validates and applies each kind of edit to a copy of the scene; applyEdit() keeps the copy
// only when every check passed.
struct EditVisitor {
  SceneSnapshot& scene;
  EditEffects& effects;
  std::string& error;

  Scenario& scenario() { return scene.scenario; }
  const ArmModel& model() { return scene.scenario.problem.model; }

  bool fail(std::string message) {
    error = std::move(message);
    return false;
  }

  bool badObstacle(int index) {
    return index < 0 || index >= static_cast<int>(scenario().obstacles.size());
  }

  // Rebuilds the problem's tasks and cost after their plain data changed.
  bool rebuild() {
    try {
      rebuildScenarioProblem(scenario());
    } catch (const std::exception& problem) {
      return fail(problem.what());
    }
    effects.structure = true;
    return true;
  }

  bool operator()(const edit::LoadScene& e) {
    Scenario candidate = e.scenario;
    try {
      const std::string armProblem = validateArmModel(candidate.problem.model);
      if (!armProblem.empty())
        return fail(armProblem);
      rebuildScenarioProblem(candidate);
      checkPosture(candidate.problem.model, candidate.plan.initialPosture);
      checkPlan(candidate.problem, candidate.plan);
      VelocityResolver probe(candidate.problem.settings);
    } catch (const std::exception& problem) {
      return fail(problem.what());
    }
    const int m = taskDimension(candidate.problem.space);
    scene.posture = candidate.plan.initialPosture;
    scene.target = candidate.plan.target;
    if (candidate.velocity) {
      scene.taskRate = candidate.velocity->taskRate;
      scene.mode = RunMode::Rates;
    } else {
      scene.taskRate = Eigen::VectorXd::Zero(m);
      scene.taskRate[0] = 0.5;  // the book's x-dot, for a switch to rates mode
      scene.mode = RunMode::Live;
    }
    scene.scenario = std::move(candidate);
    scene.compareShown = true;
    effects.replaced = true;
    return true;
  }

  // The target a drag moves: the planned x^d while a run is the subject, else the live one.
  Eigen::VectorXd& modeTarget() {
    return scene.mode == RunMode::Trajectory ? scenario().plan.target : scene.target;
  }

  bool operator()(const edit::MoveTarget& e) {
    if (!e.position.allFinite())
      return fail("target: the position must be finite");
    modeTarget().head<2>() = e.position;
    return true;
  }

  bool operator()(const edit::TurnTarget& e) {
    if (scene.target.size() < 3)
      return fail("target: the task space has no orientation");
    if (!std::isfinite(e.phi))
      return fail("target: the orientation must be finite");
    modeTarget()[2] = e.phi;
    return true;
  }

  bool operator()(const edit::SetTaskRate& e) {
    if (!e.velocity.allFinite())
      return fail("x-dot: the velocity must be finite");
    scene.taskRate.head<2>() = e.velocity;
    return true;
  }

  bool operator()(const edit::SetPosture& e) {
    try {
      checkPosture(model(), e.q);
    } catch (const std::exception& problem) {
      return fail(problem.what());
    }
    scene.posture = e.q;
    effects.posture = true;
    return true;
  }

  bool operator()(const edit::SetJointValue& e) {
    if (e.joint < 0 || e.joint >= model().dof())
      return fail("joint " + std::to_string(e.joint + 1) + ": no such joint");
    if (!std::isfinite(e.value))
      return fail("q" + std::to_string(e.joint + 1) + ": must be finite");
    double value = e.value;
    // A drag stops at the limits (a one-sided limit has an infinite other side).
    if (const std::optional<JointLimits>& limits = model().joints[e.joint].limits)
      value = std::clamp(value, limits->lower, limits->upper);
    scene.posture[e.joint] = value;
    effects.posture = true;
    return true;
  }

  bool operator()(const edit::MoveObstacle& e) {
    if (badObstacle(e.index))
      return fail(obstacleField(e.index) + ": no such obstacle");
    if (!e.centre.allFinite())
      return fail(obstacleField(e.index) + " centre: must be finite");
    scenario().obstacles[e.index].centre = e.centre;
    return true;
  }

  bool operator()(const edit::ResizeObstacle& e) {
    if (badObstacle(e.index))
      return fail(obstacleField(e.index) + ": no such obstacle");
    if (!std::isfinite(e.radius) || e.radius <= 0.0)
      return fail(obstacleField(e.index) + " radius: must be a number > 0 m");
    // A body the file sets stays as it is; the surface of influence must still enclose it.
    // Without one the body is derived from r_o and follows it.
    const std::optional<double>& body = scenario().obstacles[e.index].bodyRadius;
    if (body && e.radius < *body)
      return fail(obstacleField(e.index) + " radius: must enclose the obstacle's body (" +
                  formatNumber(*body) + " m)");
    scenario().obstacles[e.index].radius = e.radius;
    return true;
  }

  bool operator()(const edit::SetObstacleVelocity& e) {
    if (badObstacle(e.index))
      return fail(obstacleField(e.index) + ": no such obstacle");
    if (!e.velocity.allFinite())
      return fail(obstacleField(e.index) + " velocity: must be finite");
    scenario().obstacles[e.index].velocity = e.velocity;
    return true;
  }

  bool operator()(const edit::AddObstacle& e) {
    if (!e.centre.allFinite())
      return fail("obstacle centre: must be finite");
    if (!std::isfinite(e.radius) || e.radius <= 0.0)
      return fail("obstacle radius: must be a number > 0 m");
    Obstacle obstacle;
    obstacle.centre = e.centre;
    obstacle.radius = e.radius;
    scenario().obstacles.push_back(obstacle);
    effects.obstacleList = true;
    return true;
  }

  bool operator()(const edit::RemoveObstacle& e) {
    if (badObstacle(e.index))
      return fail(obstacleField(e.index) + ": no such obstacle");
    scenario().obstacles.erase(scenario().obstacles.begin() + e.index);
    effects.obstacleList = true;
    return true;
  }

  bool operator()(const edit::SetJointLimits& e) {
    if (e.joint < 0 || e.joint >= model().dof())
      return fail("joint " + std::to_string(e.joint + 1) + ": no such joint");
    const bool follows = costFollowsLimits(scenario());
    scenario().problem.model.joints[e.joint].limits = e.limits;
    const std::string problem = validateArmModel(model());
    if (!problem.empty())
      return fail(problem);
    if (follows)
      scenario().cost = costFromLimits(model(), scenario().cost->p, scenario().cost->stepGain);
    return rebuild();
  }

  bool operator()(const edit::SetArm& e) {
    Scenario candidate;
    try {
      candidate = scenarioWithArm(scenario(), e.arm);
      checkPlan(candidate.problem, candidate.plan);
      VelocityResolver probe(candidate.problem.settings);
    } catch (const std::exception& problem) {
      return fail(problem.what());
    }
    scene.posture = postureForArm(scene.posture, candidate.problem.model);
    scene.scenario = std::move(candidate);
    effects.arm = true;
    return true;
  }

  bool setSettings(const ResolverSettings& settings) {
    try {
      VelocityResolver probe(settings);
    } catch (const std::exception& problem) {
      return fail(problem.what());
    }
    scenario().problem.settings = settings;
    effects.structure = true;
    return true;
  }

  bool operator()(const edit::SetSettings& e) { return setSettings(e.settings); }

  bool operator()(const edit::SetMethod& e) {
    ResolverSettings settings = scenario().problem.settings;
    settings.method = e.method;
    const int n = model().dof();
    const int m = taskDimension(scenario().problem.space);
    // The weights a method reads start at their described defaults (Eq. 2.59).
    const MethodInfo& info = methodInfo(e.method);
    if (const MethodParameter* main = info.parameter(ParameterField::MainWeights))
      if (settings.mainWeights.size() != m)
        settings.mainWeights = Eigen::VectorXd::Constant(m, main->defaultValue);
    if (const MethodParameter* damping = info.parameter(ParameterField::DampingWeights))
      if (settings.dampingWeights.size() != n)
        settings.dampingWeights = Eigen::VectorXd::Constant(n, damping->defaultValue);
    const bool limitsOn = taskEnabled(scenario(), SessionTask::JointLimits);
    if (!setSettings(settings))
      return false;
    // Joint-limit avoidance changes form with the method: a cost for the null-space method,
    // the inequality task for the others (Sec. 2.4.1).
    if (limitsOn) {
      if (!(*this)(edit::SetTaskEnabled{SessionTask::JointLimits, false}))
        return false;
      // Where the cost cannot be built (no joint has both limits) the method still changes
      // and the avoidance goes off, as the task panel then shows; that is not a refusal.
      if (!(*this)(edit::SetTaskEnabled{SessionTask::JointLimits, true}))
        error.clear();
    }
    return rebuild();
  }

  bool operator()(const edit::SetTaskEnabled& e) {
    const ScenarioTask::Type type = taskType(e.task);
    const double weight = taskWeight(scenario(), e.task);
    std::vector<ScenarioTask> tasks = scenario().tasks;
    tasks.erase(std::remove_if(tasks.begin(), tasks.end(),
                               [type](const ScenarioTask& t) { return t.type == type; }),
                tasks.end());
    std::optional<ScenarioCost> cost = scenario().cost;
    if (e.task == SessionTask::JointLimits)
      cost.reset();
    if (e.enabled) {
      if (e.task == SessionTask::JointLimits &&
          methodInfo(scenario().problem.settings.method).usesSecondaryVector) {
        if (!anyTwoSidedLimit(model()))
          return fail(
              "joint limits: the cost (Eq. 2.88) needs at least one joint with both limits");
        cost = costFromLimits(model(), kDefaultCostP, kDefaultCostStepGain);
      } else {
        ScenarioTask added = defaultTask(type);
        taskNumber(added, weightParameter(e.task).field) = weight;
        added.recoveryGain = kLabRecoveryGain;
        tasks.push_back(added);
      }
    }
    scenario().tasks = std::move(tasks);
    scenario().cost = std::move(cost);
    return rebuild();
  }

  bool operator()(const edit::SetTaskWeight& e) {
    // The app's bound: a task is switched off by its switch, not by a zero weight.
    const TaskParameter& parameter = weightParameter(e.task);
    if (!withinBound(e.weight, parameter.formBound))
      return fail(std::string(parameter.label) + ": must be a number " +
                  boundText(parameter.formBound));
    if (ScenarioTask* found = findTask(scenario(), taskType(e.task)))
      taskNumber(*found, parameter.field) = e.weight;
    return rebuild();
  }

  bool operator()(const edit::SetCriticalPointRule& e) {
    if (ScenarioTask* found = findTask(scenario(), ScenarioTask::Type::Obstacles))
      found->criticalPoint = e.rule;
    return rebuild();
  }

  bool operator()(const edit::SetRecoveryGain& e) {
    const TaskDescription& task = taskDescription(taskType(e.task));
    const TaskParameter* gain = task.parameter(TaskField::RecoveryGain);
    if (gain == nullptr)
      return fail(std::string(task.title) + ": has no recovery gain");
    if (!withinBound(e.gain, gain->formBound))
      return fail(std::string(gain->rowLabel) + ": must be a number " + boundText(gain->formBound));
    if (ScenarioTask* found = findTask(scenario(), task.type))
      found->recoveryGain = e.gain;
    return rebuild();
  }

  bool operator()(const edit::SetCostParameters& e) {
    if (!std::isfinite(e.p) || e.p < 2.0 || e.p > kMaxCostNormOrder)
      return fail("p: must be a number from 2 to " + formatNumber(kMaxCostNormOrder));
    if (!std::isfinite(e.stepGain) || e.stepGain <= 0.0)
      return fail("cost gain k must be a number > 0");
    if (std::optional<ScenarioCost>& cost = scenario().cost) {
      if (cost->type == ScenarioCost::Type::PNorm)
        cost->p = e.p;
      cost->stepGain = e.stepGain;
    }
    return rebuild();
  }

  bool operator()(const edit::SetPlan& e) {
    // The scenario format's limits (scenario.h), so that a saved plan always loads again.
    if (!std::isfinite(e.period) || e.period < kMinPlanPeriod)
      return fail("T must be a number >= " + formatNumber(kMinPlanPeriod) + " s");
    if (e.intervals <= 0 || e.intervals > kMaxPlanIntervals)
      return fail("N must be a whole number from 1 to " + std::to_string(kMaxPlanIntervals));
    if (!std::isfinite(e.deceleration) || e.deceleration <= 0.0)
      return fail("alpha must be a number > 0");
    int intervals = e.intervals;
    if (scenario().plan.path.type == PathType::Circle &&
        !roundToCycles(scenario().plan.path.cycles, intervals))
      return false;
    TrajectoryPlan plan = scenario().plan;
    plan.period = e.period;
    plan.intervals = intervals;
    plan.deceleration = e.deceleration;
    plan.integrator = e.integrator;
    // A new dt or integrator can take a path's K_p dt past its stability bound, as on reading.
    if (const std::string problem = pathGainProblem(plan); !problem.empty())
      return fail(problem);
    scenario().plan = std::move(plan);
    effects.plan = true;
    return true;
  }

  // Makes `path`, run from `start`, the scene's path: checked as a file's would be, and for a
  // path other than a line the planned target moved to where it ends, as on reading a file.
  bool placePath(const TrajectoryPath& path, const Eigen::VectorXd& start) {
    if (const std::optional<PathIssue> issue = findScenarioPathIssue(scenario(), path, start))
      return fail(issue->field + ": " + issue->problem);
    scenario().plan.path = path;
    if (path.type != PathType::Line) {
      const Eigen::Vector2d x1 = forwardKinematics(model(), start, TaskSpace::Position).head<2>();
      scenario().plan.target.head<2>() = PathReference(path, x1, scenario().plan.period).end();
    }
    return true;
  }

  // The app rounds an N that K does not divide up to the next multiple (a file and the CLI
  // refuse it instead), within the file format's bound, and says so in the edit's note.
  bool roundToCycles(int cycles, int& intervals) {
    const long long rounded = roundUpToCycles(intervals, cycles);
    if (rounded == intervals)
      return true;
    if (rounded > kMaxPlanIntervals)
      return fail("trajectory.intervals: " + cyclesMultipleProblem(intervals, cycles));
    addNote(cyclesRoundingNote(intervals, rounded, cycles));
    intervals = static_cast<int>(rounded);
    return true;
  }

  void addNote(const std::string& note) {
    effects.note += (effects.note.empty() ? "" : "\n") + note;
  }

  bool operator()(const edit::SetPath& e) {
    TrajectoryPath path = e.path;
    const int intervalsBefore = scenario().plan.intervals;
    if (path.type == PathType::Circle) {
      if (path.cycles >= 1 && !roundToCycles(path.cycles, scenario().plan.intervals))
        return false;
      if (e.fitToReach)
        fitToReach(path);
    }
    if (!placePath(path, scenario().plan.initialPosture)) {
      scenario().plan.intervals = intervalsBefore;  // this edit is applied in place
      effects.note.clear();
      return false;
    }
    effects.path = true;
    return true;
  }

  // Path > Circle around the target: a circle that leaves the reach becomes the largest through
  // x_1 that fits, so that the menu gives a circle rather than a refusal.
  void fitToReach(TrajectoryPath& circle) {
    const Eigen::Vector2d x1 =
        forwardKinematics(model(), scenario().plan.initialPosture, TaskSpace::Position).head<2>();
    const ReachAnnulus reach = reachAnnulus(model());
    if ((circle.centre - x1).norm() < kMinPathSize) {
      // The target is x_1 itself (an arm at rest on it): the circle goes round a point a
      // quarter of the arm's length toward the base instead, and shrinks from there.
      const Eigen::Vector2d inward =
          x1.norm() > 0.0 ? Eigen::Vector2d(-x1.normalized()) : Eigen::Vector2d(-1.0, 0.0);
      circle.centre = x1 + 0.25 * model().totalLength() * inward;
      addNote("Circle: the target is the start x_1, so the circle goes round a point " +
              formatNumber(0.25 * model().totalLength()) + " m toward the base");
    }
    const CircleFit fit = fitCircleToReach(x1, circle.centre, reach.inner, reach.outer);
    if (!fit.shrunk || !(fit.radius >= kMinPathSize))
      return;  // fits already, or nothing fits: the check names the problem
    circle.centre = fit.centre;
    const std::string inner = reach.inner > 0.0 ? formatNumber(reach.inner) + " m <= " : "";
    addNote("Circle: radius " + formatNumber(fit.wantedRadius) + " m leaves the reach " + inner +
            "|x| <= " + formatNumber(reach.outer) + " m; took " + formatNumber(fit.radius) +
            " m, the largest through x_1 that fits");
  }

  bool operator()(const edit::StartFromLivePosture&) {
    // Checked before anything is written: the path must still be one from the new start.
    const Eigen::VectorXd start = scene.posture;
    const TrajectoryPath path = scenario().plan.path;
    if (!placePath(path, start))
      return false;
    scenario().plan.initialPosture = start;
    effects.start = true;
    return true;
  }

  bool operator()(const edit::AddVariant& e) {
    if (scenario().variants.size() >= kMaxVariants)
      return fail("compare: at most " + std::to_string(kMaxVariants) +
                  " variants beside the scene's method");
    ScenarioVariant variant;
    variant.label =
        e.label.empty() ? std::string(methodInfo(scenario().problem.settings.method).key) : e.label;
    variant.settings = scenario().problem.settings;
    variant.tasks = scenario().tasks;
    variant.replacesCost = true;
    variant.cost = scenario().cost;
    scenario().variants.push_back(variant);
    scene.compareShown = true;  // an arm added is an arm to see
    effects.variants = true;
    return true;
  }

  bool operator()(const edit::RemoveVariant& e) {
    if (e.index < 0 || e.index >= static_cast<int>(scenario().variants.size()))
      return fail("compare: no variant " + std::to_string(e.index + 1));
    scenario().variants.erase(scenario().variants.begin() + e.index);
    effects.variants = true;
    return true;
  }

  bool operator()(const edit::SetLiveLoop& e) {
    // The loop's own check, so that the panel's fields, a file's section and this edit agree.
    try {
      checkLiveStepOptions(liveStepOptions(e.live));
    } catch (const std::exception& problem) {
      return fail(problem.what());
    }
    scenario().live = e.live;
    effects.live = true;
    return true;
  }

  bool operator()(const edit::ResetScene&) {
    scene.posture = scenario().plan.initialPosture;
    scene.target = scenario().plan.target;
    effects.posture = true;
    return true;
  }
};

// Edits that rebuild the problem after changing the scenario's plain data may still fail at the
// rebuild, so they work on a copy. Every other edit checks everything before it writes, and is
// applied in place: a dragged target or obstacle copies no scenario.
bool editsACopy(const SceneEdit& edit) {
  return std::holds_alternative<edit::SetJointLimits>(edit) ||
         std::holds_alternative<edit::SetMethod>(edit) ||
         std::holds_alternative<edit::SetTaskEnabled>(edit) ||
         std::holds_alternative<edit::SetTaskWeight>(edit) ||
         std::holds_alternative<edit::SetCriticalPointRule>(edit) ||
         std::holds_alternative<edit::SetRecoveryGain>(edit) ||
         std::holds_alternative<edit::SetCostParameters>(edit);
}

}  // namespace

bool applyEdit(SceneSnapshot& scene, const SceneEdit& edit, EditEffects& effects,
               std::string& error) {
  EditEffects applied;
  std::string problem;
  bool ok = false;
  if (editsACopy(edit)) {
    SceneSnapshot candidate = scene;
    ok = std::visit(EditVisitor{candidate, applied, problem}, edit);
    if (ok)
      scene = std::move(candidate);
  } else {
    ok = std::visit(EditVisitor{scene, applied, problem}, edit);
  }
  if (!ok) {
    error = problem.empty() ? std::string("the edit could not be applied") : problem;
    return false;
  }
  effects = applied;
  error.clear();
  return true;
}

bool taskEnabled(const Scenario& scenario, SessionTask task) {
  if (task == SessionTask::JointLimits && scenario.cost)
    return true;
  return findTask(scenario, taskType(task)) != nullptr;
}

double taskWeight(const Scenario& scenario, SessionTask task) {
  const ScenarioTask* found = findTask(scenario, taskType(task));
  const TaskParameter& parameter = weightParameter(task);
  return found ? taskNumber(*found, parameter.field) : parameter.defaultValue;
}

CriticalPointRule criticalPointRule(const Scenario& scenario) {
  if (const ScenarioTask* found = findTask(scenario, ScenarioTask::Type::Obstacles))
    return found->criticalPoint;
  const TaskParameter& rule = taskParameter(TaskType::Obstacles, TaskField::CriticalPoint);
  return static_cast<CriticalPointRule>(rule.defaultChoice().value);
}

double recoveryGain(const Scenario& scenario, SessionTask task) {
  if (task == SessionTask::Orientation)
    return 0.0;
  const ScenarioTask* found = findTask(scenario, taskType(task));
  return found ? found->recoveryGain : kLabRecoveryGain;
}

}  // namespace redlab
