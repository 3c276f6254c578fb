#include "scene_document.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "redlab/kinematics.h"
#include "redlab/tasks/joint_limit_task.h"
#include "scenario_library.h"

namespace redlab::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Weights a task gets when it is first switched on: the book's values (Examples 2.7 and 2.9).
constexpr double kDefaultOrientationWeight = 1.0;
constexpr double kDefaultJointLimitW0 = 50.0;
constexpr double kDefaultObstacleWeight = 1000.0;
// The app's obstacle task pushes a link that is inside a surface of influence back out
// (obstacle_task.h); the book's task (k_r = 0) would leave a link where a drag dropped it.
constexpr double kDefaultRecoveryGain = 2.0;
// The p-norm cost's range for a joint without two-sided limits: wide enough that its gradient
// is negligible, so only limited joints are pushed toward the middle of their range.
constexpr double kUnlimitedCostRange = 1e3;

QString fromStd(const std::string& text) {
  return QString::fromStdString(text);
}

double microsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

bool finite2(const Eigen::Vector2d& v) {
  return v.allFinite();
}

ScenarioTask* findTask(Scenario& scenario, ScenarioTask::Type type) {
  for (ScenarioTask& task : scenario.tasks)
    if (task.type == type)
      return &task;
  return nullptr;
}

const ScenarioTask* findTask(const Scenario& scenario, ScenarioTask::Type type) {
  for (const ScenarioTask& task : scenario.tasks)
    if (task.type == type)
      return &task;
  return nullptr;
}

ScenarioTask::Type taskType(SceneTask task) {
  switch (task) {
    case SceneTask::Orientation:
      return ScenarioTask::Type::Orientation;
    case SceneTask::JointLimits:
      return ScenarioTask::Type::JointLimits;
    case SceneTask::Obstacles:
      return ScenarioTask::Type::Obstacles;
  }
  return ScenarioTask::Type::Orientation;
}

// The p-norm joint-range cost of Eq. 2.88 built from the arm's limits.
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

bool anyTwoSidedLimit(const ArmModel& model) {
  for (const Joint& joint : model.joints)
    if (joint.limits && joint.limits->twoSided())
      return true;
  return false;
}

QString checkFinitePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0)
    return QString("%1 must be a number > 0").arg(field);
  return {};
}

// Drops the samples of a live trace from before `oldest` (s).
void dropSamplesBefore(std::deque<TraceSample>& trace, double oldest) {
  while (!trace.empty() && trace.front().time < oldest)
    trace.pop_front();
}

// Appends one arm's state after a live step to `trace` at `time` and drops the samples older
// than kTraceSeconds. The oldest sample, once out of the window, is reused for the new one:
// its vectors already have the right sizes, so a full trace allocates no vectors per frame.
void appendTraceSample(std::deque<TraceSample>& trace, double time, const Eigen::VectorXd& q,
                       const LiveStepResult& step) {
  const double oldest = time - SceneDocument::kTraceSeconds;
  TraceSample sample;
  if (!trace.empty() && trace.front().time < oldest) {
    sample = std::move(trace.front());
    trace.pop_front();
  }
  sample.time = time;
  sample.q = q;
  sample.jointRates = step.jointRates;
  sample.x = step.x;
  if (step.rates.jacobian.cols() == sample.jointRates.size()) {
    sample.velocity.resize(step.rates.jacobian.rows());
    sample.velocity.noalias() = step.rates.jacobian * sample.jointRates;
  } else {
    sample.velocity.setZero(sample.x.size());
  }
  sample.trackingError = step.error.size() >= 2 ? step.error.head<2>().norm() : 0.0;
  trace.push_back(std::move(sample));
  dropSamplesBefore(trace, oldest);
}

}  // namespace

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), checker_(collisionOptions()) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(static_cast<int>(std::lround(1000.0 * liveOptions_.timeStep)));
  connect(&timer_, &QTimer::timeout, this, &SceneDocument::step);
  const QString problem = applyScenario(defaultScenario());
  if (!problem.isEmpty())
    throw std::logic_error("the built-in default scene is invalid: " + problem.toStdString());
  setStatus(
      "Drag the red target: the arm follows it. Drag an obstacle onto a link to see "
      "avoidance push it away.",
      false);
}

Scenario SceneDocument::defaultScenario() {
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
  scenario.problem.settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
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
  ScenarioTask limits;
  limits.type = ScenarioTask::Type::JointLimits;
  limits.w0 = kDefaultJointLimitW0;
  ScenarioTask avoid;
  avoid.type = ScenarioTask::Type::Obstacles;
  avoid.weight = kDefaultObstacleWeight;
  avoid.criticalPoint = CriticalPointRule::ClampToLink;
  avoid.recoveryGain = kDefaultRecoveryGain;
  scenario.tasks = {limits, avoid};
  rebuildScenarioProblem(scenario);
  return scenario;
}

CollisionCheckOptions SceneDocument::collisionOptions() {
  // Links are 2 cm capsules; an obstacle's body is its surface of influence less the link
  // thickness (the book adds the thickness to the radius, Sec. 2.4.2). The avoidance task then
  // holds a guarded link about 1 cm clear of the body (collision_check.h).
  CollisionCheckOptions options;
  options.linkThickness = kLinkThickness;
  options.shape = LinkShape::Capsule;
  options.obstacleRadiusScale = 1.0;
  options.obstacleRadiusMargin = kLinkThickness;
  return options;
}

Eigen::Vector3d SceneDocument::endEffector() const {
  return forwardKinematics(model(), shownPosture_, TaskSpace::PositionOrientation);
}

bool SceneDocument::taskEnabled(SceneTask task) const {
  if (task == SceneTask::JointLimits && scenario_.cost)
    return true;
  return findTask(scenario_, taskType(task)) != nullptr;
}

double SceneDocument::taskWeight(SceneTask task) const {
  const ScenarioTask* found = findTask(scenario_, taskType(task));
  switch (task) {
    case SceneTask::Orientation:
      return found ? found->weight : kDefaultOrientationWeight;
    case SceneTask::JointLimits:
      return found ? found->w0 : kDefaultJointLimitW0;
    case SceneTask::Obstacles:
      return found ? found->weight : kDefaultObstacleWeight;
  }
  return 0.0;
}

Eigen::VectorXd SceneDocument::jointLimitWeights() const {
  const int n = model().dof();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(n);
  const double w0 = taskWeight(SceneTask::JointLimits);
  for (int i = 0; i < n && i < shownPosture_.size(); ++i)
    if (const auto& limits = model().joints[i].limits)
      weights[i] = jointLimitWeight(shownPosture_[i], *limits, w0);
  return weights;
}

// ---- Scene -------------------------------------------------------------------------------

QString SceneDocument::applyScenario(Scenario candidate) {
  try {
    const std::string armProblem = validateArmModel(candidate.problem.model);
    if (!armProblem.empty())
      return fromStd(armProblem);
    rebuildScenarioProblem(candidate);
    checkPosture(candidate.problem.model, candidate.plan.initialPosture);
    checkPlan(candidate.problem, candidate.plan);
    ResolverSettings settings = candidate.problem.settings;
    settings.computeSingularValues = true;
    resolver_.setSettings(settings);
    candidate.problem.settings = settings;
  } catch (const std::exception& error) {
    return fromStd(error.what());
  }
  scenario_ = std::move(candidate);
  {
    // Walls for moving obstacles: a square half again as wide as the arm's reach.
    double reach = std::max(0.5, model().totalLength());
    for (const Joint& joint : model().joints)
      if (joint.type == JointType::Prismatic && joint.limits && std::isfinite(joint.limits->upper))
        reach += std::max(0.0, joint.limits->upper);
    const double half = 1.5 * reach + 0.5;
    motion_ = std::make_unique<ObstacleMotion>(Eigen::Vector2d::Constant(-half),
                                               Eigen::Vector2d::Constant(half));
  }
  if (const ScenarioTask* avoid = findTask(scenario_, ScenarioTask::Type::Obstacles)) {
    criticalPointRule_ = avoid->criticalPoint;
    recoveryGain_ = avoid->recoveryGain;
  }
  livePosture_ = scenario_.plan.initialPosture;
  target_ = scenario_.plan.target;
  const int m = taskDimension(scenario_.problem.space);
  taskRate_ = scenario_.velocity ? scenario_.velocity->taskRate : Eigen::VectorXd::Zero(m);
  if (!scenario_.velocity)
    taskRate_[0] = 0.5;  // the book's x-dot, for a switch to rates mode
  mode_ = scenario_.velocity ? RunMode::Rates : RunMode::Live;
  clearTraces();
  liveTime_ = 0.0;
  lastStep_ = LiveStepResult{};
  dropTrajectory();
  rebuildGhosts(false);
  refreshDerived();
  emit sceneChanged();
  emit modeChanged(mode_);
  emitFrame();
  return {};
}

QString SceneDocument::loadScenario(const Scenario& scenario) {
  const QString problem = applyScenario(scenario);
  if (!problem.isEmpty()) {
    setStatus("The scene was not changed: " + problem, true);
    return problem;
  }
  emit edited();
  QString message = "Loaded " + fromStd(scenario_.title);
  for (const std::string& warning : scenario_.warnings)
    message += "\nNote: " + fromStd(warning);
  // A velocity example may be built to fail at its posture (Example 2.2 b): say so at once.
  const bool failed = mode_ == RunMode::Rates && !lastStep_.ok();
  if (failed)
    message += QString("\n%1: %2")
                   .arg(methodInfo(settings().method).title)
                   .arg(fromStd(lastStep_.message));
  setStatus(message, failed);
  return {};
}

QString SceneDocument::loadScenarioFile(const QString& path) {
  Scenario scenario;
  try {
    scenario = readScenario(path);
  } catch (const std::exception& error) {
    const QString problem = fromStd(error.what());
    setStatus("The scene was not changed: " + problem, true);
    return problem;
  }
  return loadScenario(scenario);
}

QString SceneDocument::setTarget(const Eigen::Vector2d& position) {
  if (!finite2(position))
    return "target: the position must be finite";
  target_.head<2>() = position;
  sceneEdited();
  return {};
}

QString SceneDocument::setTaskRate(const Eigen::Vector2d& velocity) {
  if (!finite2(velocity))
    return "x-dot: the velocity must be finite";
  taskRate_.head<2>() = velocity;
  sceneEdited();
  return {};
}

QString SceneDocument::setTargetOrientation(double phi) {
  if (target_.size() < 3)
    return "target: the task space has no orientation";
  if (!std::isfinite(phi))
    return "target: the orientation must be finite";
  target_[2] = phi;
  sceneEdited();
  return {};
}

QString SceneDocument::setPosture(const Eigen::VectorXd& q) {
  try {
    checkPosture(model(), q);
  } catch (const std::exception& error) {
    return fromStd(error.what());
  }
  livePosture_ = q;
  if (mode_ == RunMode::Trajectory) {
    mode_ = RunMode::Live;
    emit modeChanged(mode_);
  }
  dropTrajectory();
  rebuildGhosts(false);  // every arm starts again from the posture set
  sceneEdited();
  return {};
}

QString SceneDocument::editObstacle(int index, const QString& problem,
                                    const std::function<void(Obstacle&)>& apply) {
  if (index < 0 || index >= static_cast<int>(obstacles().size()))
    return QString("obstacle O%1: no such obstacle").arg(index + 1);
  if (!problem.isEmpty())
    return QString("obstacle O%1 %2").arg(index + 1).arg(problem);
  apply(scenario_.obstacles[index]);
  rebuildScenarioProblem(scenario_);
  sceneEdited();
  return {};
}

QString SceneDocument::moveObstacle(int index, const Eigen::Vector2d& centre) {
  return editObstacle(index, finite2(centre) ? QString() : "centre: must be finite",
                      [&](Obstacle& obstacle) { obstacle.centre = centre; });
}

QString SceneDocument::setObstacleRadius(int index, double radius) {
  const bool valid = std::isfinite(radius) && radius > 0.0;
  return editObstacle(index, valid ? QString() : "radius: must be a number > 0 m",
                      [&](Obstacle& obstacle) { obstacle.radius = radius; });
}

QString SceneDocument::setObstacleVelocity(int index, const Eigen::Vector2d& velocity) {
  return editObstacle(index, finite2(velocity) ? QString() : "velocity: must be finite",
                      [&](Obstacle& obstacle) { obstacle.velocity = velocity; });
}

QString SceneDocument::addObstacle(const Eigen::Vector2d& centre, double radius, int* index) {
  if (!finite2(centre))
    return "obstacle centre: must be finite";
  if (!std::isfinite(radius) || radius <= 0.0)
    return "obstacle radius: must be a number > 0 m";
  Obstacle obstacle;
  obstacle.centre = centre;
  obstacle.radius = radius;
  scenario_.obstacles.push_back(obstacle);
  rebuildScenarioProblem(scenario_);
  if (index)
    *index = static_cast<int>(scenario_.obstacles.size()) - 1;
  emit sceneChanged();
  sceneEdited();
  return {};
}

QString SceneDocument::removeObstacle(int index) {
  if (index < 0 || index >= static_cast<int>(obstacles().size()))
    return QString("obstacle O%1: no such obstacle").arg(index + 1);
  scenario_.obstacles.erase(scenario_.obstacles.begin() + index);
  rebuildScenarioProblem(scenario_);
  emit sceneChanged();
  sceneEdited();
  return {};
}

QString SceneDocument::setJointLimits(int joint, const std::optional<JointLimits>& limits) {
  if (joint < 0 || joint >= model().dof())
    return QString("joint %1: no such joint").arg(joint + 1);
  Scenario candidate = scenario_;
  candidate.problem.model.joints[joint].limits = limits;
  const std::string problem = validateArmModel(candidate.problem.model);
  if (!problem.empty())
    return fromStd(problem);
  // A cost the app derived from the limits follows them; one read from a file keeps its numbers.
  if (candidate.cost && costFollowsLimits_)
    candidate.cost =
        costFromLimits(candidate.problem.model, candidate.cost->p, candidate.cost->stepGain);
  return commitScenario(std::move(candidate));
}

// ---- Method ------------------------------------------------------------------------------

QString SceneDocument::setMethod(Method method) {
  ResolverSettings settings = scenario_.problem.settings;
  settings.method = method;
  const int n = model().dof();
  const int m = taskDimension(scenario_.problem.space);
  if (method == Method::ConfigurationControl) {
    if (settings.mainWeights.size() != m)
      settings.mainWeights = Eigen::VectorXd::Ones(m);
    if (settings.dampingWeights.size() != n)
      settings.dampingWeights = Eigen::VectorXd::Constant(n, 0.1);
  }
  const bool limitsWereOn = taskEnabled(SceneTask::JointLimits);
  // One request, one edit: the steps below would each report one (an undo stack would need
  // three undos for one change of method).
  ++editBatch_;
  QString problem = setSettings(settings);
  // Joint-limit avoidance changes form with the method: a cost for the null-space method, the
  // inequality task for the others (Sec. 2.4.1).
  if (problem.isEmpty() && limitsWereOn) {
    setTaskEnabled(SceneTask::JointLimits, false);
    setTaskEnabled(SceneTask::JointLimits, true);
  }
  --editBatch_;
  if (!problem.isEmpty())
    return problem;
  emit edited();
  return {};
}

QString SceneDocument::setSettings(const ResolverSettings& settings) {
  ResolverSettings candidate = settings;
  candidate.computeSingularValues = true;
  try {
    VelocityResolver probe(candidate);
    resolver_.setSettings(candidate);
  } catch (const std::exception& error) {
    return fromStd(error.what());
  }
  scenario_.problem.settings = candidate;
  lastStep_.status = SolveStatus::Ok;
  if (statusIsError_)
    setStatus(QString(), false);
  emit sceneChanged();
  sceneEdited();
  return {};
}

QString SceneDocument::setTaskEnabled(SceneTask task, bool enabled) {
  Scenario candidate = scenario_;
  const ScenarioTask::Type type = taskType(task);
  const double weight = taskWeight(task);
  candidate.tasks.erase(std::remove_if(candidate.tasks.begin(), candidate.tasks.end(),
                                       [type](const ScenarioTask& t) { return t.type == type; }),
                        candidate.tasks.end());
  if (task == SceneTask::JointLimits)
    candidate.cost.reset();
  if (enabled) {
    if (task == SceneTask::JointLimits && settings().method == Method::NullSpace) {
      if (!anyTwoSidedLimit(model()))
        return "joint limits: the cost (Eq. 2.88) needs at least one joint with both limits";
      candidate.cost = costFromLimits(model(), costP_, costStepGain_);
      costFollowsLimits_ = true;
    } else {
      ScenarioTask added;
      added.type = type;
      added.weight = weight;
      added.w0 = weight;
      added.criticalPoint = criticalPointRule_;
      added.recoveryGain = recoveryGain_;
      candidate.tasks.push_back(added);
    }
  }
  const QString problem = commitScenario(std::move(candidate));
  if (problem.isEmpty() && task == SceneTask::JointLimits && !enabled)
    costFollowsLimits_ = false;
  return problem;
}

QString SceneDocument::setTaskWeight(SceneTask task, double weight) {
  if (!std::isfinite(weight) || weight <= 0.0)
    return task == SceneTask::JointLimits ? "W_0: must be a number > 0"
                                          : "W_c: must be a number > 0";
  return editObstacleTask(task, [&](ScenarioTask& found) {
    if (task == SceneTask::JointLimits)
      found.w0 = weight;
    else
      found.weight = weight;
  });
}

QString SceneDocument::setCriticalPointRule(CriticalPointRule rule) {
  criticalPointRule_ = rule;
  return editObstacleTask(SceneTask::Obstacles,
                          [&](ScenarioTask& found) { found.criticalPoint = rule; });
}

QString SceneDocument::setRecoveryGain(double gain) {
  if (!std::isfinite(gain) || gain < 0.0)
    return "push-out gain k_r: must be a number >= 0";
  recoveryGain_ = gain;
  return editObstacleTask(SceneTask::Obstacles,
                          [&](ScenarioTask& found) { found.recoveryGain = gain; });
}

QString SceneDocument::editObstacleTask(SceneTask task,
                                        const std::function<void(ScenarioTask&)>& apply) {
  Scenario candidate = scenario_;
  if (ScenarioTask* found = findTask(candidate, taskType(task)))
    apply(*found);
  return commitScenario(std::move(candidate));
}

QString SceneDocument::setCostParameters(double p, double stepGain) {
  if (!std::isfinite(p) || p < 2.0)
    return "p: must be a number >= 2";
  if (QString problem = checkFinitePositive(stepGain, "cost gain k"); !problem.isEmpty())
    return problem;
  costP_ = p;
  costStepGain_ = stepGain;
  Scenario candidate = scenario_;
  if (candidate.cost) {
    if (candidate.cost->type == ScenarioCost::Type::PNorm)
      candidate.cost->p = p;
    candidate.cost->stepGain = stepGain;
  }
  return commitScenario(std::move(candidate));
}

QString SceneDocument::commitScenario(Scenario candidate) {
  try {
    rebuildScenarioProblem(candidate);
  } catch (const std::exception& error) {
    return fromStd(error.what());
  }
  scenario_ = std::move(candidate);
  emit sceneChanged();
  sceneEdited();
  return {};
}

QString SceneDocument::setLiveOptions(const LiveStepOptions& options) {
  try {
    checkLiveStepOptions(options);
  } catch (const std::exception& error) {
    return fromStd(error.what());
  }
  liveOptions_ = options;
  timer_.setInterval(static_cast<int>(std::lround(1000.0 * options.timeStep)));
  emit sceneChanged();
  return {};
}

// ---- Running -----------------------------------------------------------------------------

QString SceneDocument::setMode(RunMode mode) {
  if (mode == mode_)
    return {};
  if (mode == RunMode::Trajectory && !trajectory_)
    return planTrajectory();
  if (mode_ == RunMode::Rates) {
    // Leaving rates mode: the arm starts at rest on its current end-effector position.
    target_ = forwardKinematics(model(), livePosture_, scenario_.problem.space);
    lastStep_ = LiveStepResult{};
  }
  mode_ = mode;
  refreshDerived();
  emit modeChanged(mode_);
  emitFrame();
  return {};
}

void SceneDocument::setRunning(bool running) {
  if (running == timer_.isActive())
    return;
  if (running) {
    if (mode_ == RunMode::Trajectory && trajectory_ && cursor_ >= trajectory_->size() - 1)
      setCursor(0);
    timer_.start();
  } else {
    timer_.stop();
  }
  emit runningChanged(running);
}

void SceneDocument::step() {
  if (mode_ == RunMode::Rates) {
    refreshDerived();
    emit frameChanged();
    return;
  }
  if (mode_ != RunMode::Trajectory) {
    liveFrame();
    return;
  }
  if (!trajectory_)
    return;
  // Real-time playback: the timeline advances one display frame of time per call.
  const double dt = scenario_.plan.period / scenario_.plan.intervals;
  const int last = trajectory_->size() - 1;
  playbackTime_ += liveOptions_.timeStep;
  const int next = std::min(last, static_cast<int>(std::floor(playbackTime_ / dt + 1e-9)));
  showSample(next);
  if (next >= last)
    setRunning(false);
}

bool SceneDocument::anyObstacleMoving() const {
  for (const Obstacle& obstacle : scenario_.obstacles)
    if (obstacle.velocity.squaredNorm() > 0.0)
      return true;
  return false;
}

void SceneDocument::liveFrame() {
  if (anyObstacleMoving()) {
    // Box2D moves the obstacles; the avoidance task sees where they are and how fast they go
    // (Eq. 2.106), for the scene's arm and for every ghost.
    motion_->step(scenario_.obstacles, liveOptions_.timeStep);
    rebuildScenarioProblem(scenario_);
    if (!ghosts_.empty())
      rebuildGhosts(true);
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    liveStep(scenario_.problem, resolver_, liveOptions_, target_, livePosture_, lastStep_);
  } catch (const std::exception& error) {
    // Sizes that do not fit the method (e.g. the augmented method without n - m task rows).
    lastStep_.status = SolveStatus::InvalidInput;
    lastStep_.message = error.what();
  }
  timing_.solverMicros = microsSince(start);
  liveTime_ += liveOptions_.timeStep;
  if (!lastStep_.ok()) {
    const QString message = QString("%1: %2 (the posture is kept)")
                                .arg(methodInfo(settings().method).title)
                                .arg(fromStd(lastStep_.message));
    if (message != status_)
      setStatus(message, true);
  } else if (statusIsError_) {
    setStatus(QString(), false);
  }
  refreshDerived();
  ++liveFrames_;
  if (!ghosts_.empty()) {
    accumulateFigures(mainFigures_, livePosture_, lastStep_, collisions_, timing_.solverMicros);
    stepGhosts();
  }
  recordTrace();
  emit frameChanged();
}

QString SceneDocument::planTrajectory() {
  return runPlan(false);
}

QString SceneDocument::runPlan(bool keepCursor) {
  TrajectoryPlan plan = scenario_.plan;
  plan.initialPosture = livePosture_;
  plan.target = target_;
  TrajectoryResult result;
  const auto started = std::chrono::steady_clock::now();
  try {
    result = runTrajectory(scenario_.problem, plan);
  } catch (const std::exception& error) {
    const QString problem = fromStd(error.what());
    setStatus("No trajectory: " + problem, true);
    return problem;
  }
  if (result.size() == 0) {
    setStatus("No trajectory: the method failed at the first step", true);
    return "the method failed at the first step";
  }
  const bool modeChanges = mode_ != RunMode::Trajectory;
  if (!ghosts_.empty()) {
    const double mainMillis = 1e-3 * microsSince(started);
    mainFigures_ = figuresOf(std::string("scene: ") + methodInfo(settings().method).key, model(),
                             result, scenario_.obstacles, collisionOptions());
    mainFigures_.solveMillis = mainMillis;
    for (GhostArm& ghost : ghosts_) {
      const auto start = std::chrono::steady_clock::now();
      try {
        ghost.run = runTrajectory(ghost.problem, plan);
        ghost.figures = figuresOf(ghost.label.toStdString(), model(), *ghost.run,
                                  scenario_.obstacles, collisionOptions());
      } catch (const std::exception& error) {
        ghost.run.reset();
        ghost.figures = ComparisonFigures{};
        ghost.figures.label = ghost.label.toStdString();
        ghost.figures.failed = true;
        ghost.figures.message = error.what();
      }
      ghost.figures.solveMillis = 1e-3 * microsSince(start);
    }
    emit comparisonChanged();
  }
  trajectory_ = std::move(result);
  plannedStart_ = trajectory_->history.x.col(0);
  plannedTarget_ = plan.target;
  mode_ = RunMode::Trajectory;
  cursor_ = keepCursor ? std::min(cursor_, trajectory_->size() - 1) : 0;
  playbackTime_ = trajectory_->history.time[cursor_];
  const TrajectoryResult& run = *trajectory_;
  QString summary = QString("Trajectory of %1 steps (T = %2 s, N = %3, alpha = %4): ")
                        .arg(run.size() - 1)
                        .arg(plan.period)
                        .arg(plan.intervals)
                        .arg(plan.deceleration);
  if (run.failed)
    summary += "the method failed: " + fromStd(run.message);
  else if (run.reachedTarget)
    summary += QString("reached the target, residual %1 mm").arg(1e3 * run.residual, 0, 'f', 3);
  else
    summary +=
        QString("did NOT reach the target, residual %1 mm").arg(1e3 * run.residual, 0, 'f', 1);
  setStatus(summary, run.failed || !run.reachedTarget);
  refreshDerived();
  emit trajectoryChanged();
  if (modeChanges)
    emit modeChanged(mode_);
  emit cursorChanged(cursor_);
  emit frameChanged();
  return {};
}

SceneSnapshot SceneDocument::snapshot() const {
  return {scenario_, livePosture_, target_, taskRate_, mode_};
}

Scenario SceneDocument::currentScenario() const {
  Scenario scenario = scenario_;
  scenario.plan.initialPosture = livePosture_;
  scenario.plan.target = target_;
  if (mode_ == RunMode::Rates) {
    VelocityExercise exercise = scenario.velocity.value_or(VelocityExercise{});
    exercise.taskRate = taskRate_;
    scenario.velocity = exercise;
  }
  return scenario;
}

QString SceneDocument::restore(const SceneSnapshot& snapshot) {
  Scenario candidate = snapshot.scenario;
  try {
    rebuildScenarioProblem(candidate);
    checkPosture(candidate.problem.model, snapshot.posture);
    resolver_.setSettings(candidate.problem.settings);
  } catch (const std::exception& error) {
    return fromStd(error.what());
  }
  scenario_ = std::move(candidate);
  livePosture_ = snapshot.posture;
  target_ = snapshot.target;
  taskRate_ = snapshot.taskRate;
  const bool wasTrajectory = mode_ == RunMode::Trajectory && trajectory_;
  mode_ = snapshot.mode == RunMode::Trajectory ? RunMode::Live : snapshot.mode;
  dropTrajectory();
  rebuildGhosts(false);
  refreshDerived();
  emit sceneChanged();
  emit modeChanged(mode_);
  if (wasTrajectory && snapshot.mode == RunMode::Trajectory)
    runPlan(true);  // re-run: the restored scene's trajectory
  else
    emit frameChanged();
  return {};
}

// ---- Compare mode ------------------------------------------------------------------------

std::vector<ComparisonFigures> SceneDocument::comparison() const {
  std::vector<ComparisonFigures> rows;
  if (ghosts_.empty())
    return rows;
  rows.push_back(mainFigures_);
  rows.front().label = std::string("scene: ") + methodInfo(settings().method).key;
  for (const GhostArm& ghost : ghosts_)
    rows.push_back(ghost.figures);
  return rows;
}

QString SceneDocument::addVariant(const QString& label) {
  constexpr std::size_t kMaxGhosts = 4;
  if (scenario_.variants.size() >= kMaxGhosts)
    return QString("compare: at most %1 variants beside the scene's method").arg(kMaxGhosts);
  ScenarioVariant variant;
  variant.label =
      label.isEmpty() ? std::string(methodInfo(settings().method).key) : label.toStdString();
  variant.settings = settings();
  variant.tasks = scenario_.tasks;
  variant.replacesCost = true;
  variant.cost = scenario_.cost;
  scenario_.variants.push_back(variant);
  variantsEdited();
  return {};
}

QString SceneDocument::removeVariant(int index) {
  if (index < 0 || index >= static_cast<int>(scenario_.variants.size()))
    return QString("compare: no variant %1").arg(index + 1);
  scenario_.variants.erase(scenario_.variants.begin() + index);
  // The ghosts behind it move up a place and keep their traces (rebuildGhosts matches by place).
  if (index < static_cast<int>(ghosts_.size()))
    ghosts_.erase(ghosts_.begin() + index);
  variantsEdited();
  return {};
}

void SceneDocument::variantsEdited() {
  // Every arm starts again together, so the figures compare like with like.
  rebuildGhosts(false);
  emit edited();
  if (mode_ == RunMode::Trajectory && trajectory_)
    runPlan(true);
  else
    emitFrame();
}

void SceneDocument::rebuildGhosts(bool keepPostures) {
  std::vector<GhostArm> rebuilt;
  for (std::size_t i = 0; i < scenario_.variants.size(); ++i) {
    const ScenarioVariant& variant = scenario_.variants[i];
    ResolverSettings settings = variant.settings;
    settings.computeSingularValues = true;
    GhostArm ghost{QString::fromStdString(variant.label),
                   variantProblem(scenario_, variant),
                   VelocityResolver(settings),
                   livePosture_,
                   {},
                   {},
                   {},
                   std::nullopt};
    ghost.problem.settings = settings;
    ghost.figures.label = variant.label;
    if (keepPostures && i < ghosts_.size() && ghosts_[i].posture.size() == livePosture_.size()) {
      ghost.posture = ghosts_[i].posture;
      ghost.figures = ghosts_[i].figures;
    }
    // The trace goes on through a restart, as the scene's own does; a different variant in
    // this place (an undo, another scene) starts its own.
    if (i < ghosts_.size() && ghosts_[i].label == ghost.label)
      ghost.trace = std::move(ghosts_[i].trace);
    rebuilt.push_back(std::move(ghost));
  }
  ghosts_ = std::move(rebuilt);
  if (!keepPostures) {
    mainFigures_ = ComparisonFigures{};
    liveFrames_ = 0;
  }
  emit comparisonChanged();
}

void SceneDocument::accumulateFigures(ComparisonFigures& figures, const Eigen::VectorXd& q,
                                      const LiveStepResult& step, const CollisionReport& collisions,
                                      double micros) {
  if (step.x.size() >= 2)
    figures.finalError =
        (target_.head<2>() - forwardKinematics(model(), q, TaskSpace::Position)).norm();
  if (step.jointRates.size() > 0)
    figures.largestJointRate =
        std::max(figures.largestJointRate, step.jointRates.cwiseAbs().maxCoeff());
  if (liveFrames_ <= 1 || collisions.minClearance < figures.smallestClearance)
    figures.smallestClearance = collisions.minClearance;
  figures.limitViolations += jointsOutsideLimits(model(), q) > 0 ? 1 : 0;
  figures.collidingSteps += collisions.anyOverlap ? 1 : 0;
  // A running mean of the solve time per frame (reported in ms like a run's).
  figures.solveMillis += (1e-3 * micros - figures.solveMillis) / std::max(1, liveFrames_);
  figures.failed = !step.ok();
  figures.message = step.message;
}

void SceneDocument::stepGhosts() {
  for (GhostArm& ghost : ghosts_) {
    const auto start = std::chrono::steady_clock::now();
    try {
      liveStep(ghost.problem, ghost.resolver, liveOptions_, target_, ghost.posture, ghost.step);
    } catch (const std::exception& error) {
      ghost.step.status = SolveStatus::InvalidInput;
      ghost.step.message = error.what();
    }
    const double micros = microsSince(start);
    try {
      checker_.check(model(), ghost.posture, scenario_.obstacles, ghost.collisions);
    } catch (const std::exception&) {
      ghost.collisions = CollisionReport{};
    }
    accumulateFigures(ghost.figures, ghost.posture, ghost.step, ghost.collisions, micros);
    // A failed step records nothing (its rates are not the arm's), but the window still moves.
    if (ghost.step.ok())
      appendTraceSample(ghost.trace, liveTime_, ghost.posture, ghost.step);
    else
      dropSamplesBefore(ghost.trace, liveTime_ - kTraceSeconds);
  }
}

void SceneDocument::showGhostsAtCursor() {
  for (GhostArm& ghost : ghosts_) {
    if (!ghost.run || ghost.run->size() == 0)
      continue;
    ghost.posture = ghost.run->history.q.col(std::min(cursor_, ghost.run->size() - 1));
    try {
      checker_.check(model(), ghost.posture, scenario_.obstacles, ghost.collisions);
    } catch (const std::exception&) {
      ghost.collisions = CollisionReport{};
    }
  }
}

void SceneDocument::sceneEdited() {
  if (editBatch_ == 0)
    emit edited();
  // The ghosts run the edited scene too (moved obstacles, new limits), from where they are.
  if (!ghosts_.empty())
    rebuildGhosts(true);
  if (mode_ == RunMode::Trajectory && trajectory_) {
    runPlan(true);
    return;
  }
  emitFrame();
}

QString SceneDocument::setPlan(double period, int intervals, double deceleration,
                               Integrator integrator) {
  if (QString problem = checkFinitePositive(period, "T"); !problem.isEmpty())
    return problem;
  if (intervals <= 0 || intervals > kMaxIntervals)
    return QString("N must be an integer from 1 to %1").arg(kMaxIntervals);
  if (QString problem = checkFinitePositive(deceleration, "alpha"); !problem.isEmpty())
    return problem;
  scenario_.plan.period = period;
  scenario_.plan.intervals = intervals;
  scenario_.plan.deceleration = deceleration;
  scenario_.plan.integrator = integrator;
  emit edited();
  emit sceneChanged();
  return {};
}

void SceneDocument::setCursor(int sample) {
  if (!trajectory_)
    return;
  showSample(sample);
  playbackTime_ = trajectory_->history.time[cursor_];
}

void SceneDocument::showSample(int sample) {
  const int clamped = std::clamp(sample, 0, trajectory_->size() - 1);
  if (mode_ != RunMode::Trajectory) {
    mode_ = RunMode::Trajectory;
    emit modeChanged(mode_);
  }
  cursor_ = clamped;
  refreshDerived();
  emit cursorChanged(cursor_);
  emit frameChanged();
}

void SceneDocument::stepCursor(int delta) {
  setCursor(cursor_ + delta);
}

void SceneDocument::reset() {
  setRunning(false);
  if (mode_ == RunMode::Trajectory && trajectory_) {
    setCursor(0);
    return;
  }
  livePosture_ = scenario_.plan.initialPosture;
  target_ = scenario_.plan.target;
  clearTraces();
  liveTime_ = 0.0;
  lastStep_ = LiveStepResult{};
  rebuildGhosts(false);
  sceneEdited();
}

// ---- Internals ---------------------------------------------------------------------------

void SceneDocument::setStatus(const QString& message, bool error) {
  status_ = message;
  statusIsError_ = error;
  emit statusChanged();
}

void SceneDocument::refreshDerived() {
  if (mode_ == RunMode::Trajectory && trajectory_)
    shownPosture_ = trajectory_->history.q.col(cursor_);
  else
    shownPosture_ = livePosture_;
  if (mode_ == RunMode::Rates)
    resolveShownRates();
  if (mode_ == RunMode::Trajectory && trajectory_)
    showGhostsAtCursor();
  const auto start = std::chrono::steady_clock::now();
  try {
    checker_.check(model(), shownPosture_, scenario_.obstacles, collisions_);
  } catch (const std::exception&) {
    collisions_ = CollisionReport{};
  }
  timing_.collisionMicros = microsSince(start);
}

void SceneDocument::resolveShownRates() {
  const auto start = std::chrono::steady_clock::now();
  lastStep_.x = forwardKinematics(model(), shownPosture_, scenario_.problem.space);
  lastStep_.error = Eigen::VectorXd::Zero(lastStep_.x.size());
  lastStep_.plannedVelocity = taskRate_;
  lastStep_.rateScale = 1.0;
  try {
    resolveRates(scenario_.problem, resolver_, shownPosture_, taskRate_, lastStep_.rates);
    lastStep_.status = lastStep_.rates.resolution.status;
    lastStep_.message = lastStep_.rates.resolution.message;
  } catch (const std::exception& error) {
    lastStep_.status = SolveStatus::InvalidInput;
    lastStep_.message = error.what();
  }
  lastStep_.jointRates = lastStep_.ok() ? lastStep_.rates.resolution.jointRates
                                        : Eigen::VectorXd::Zero(shownPosture_.size());
  timing_.solverMicros = microsSince(start);
  const QString message = lastStep_.ok() ? QString()
                                         : QString("%1: %2")
                                               .arg(methodInfo(settings().method).title)
                                               .arg(fromStd(lastStep_.message));
  if (message != status_ && (!message.isEmpty() || statusIsError_))
    setStatus(message, !message.isEmpty());
}

void SceneDocument::recordTrace() {
  appendTraceSample(trace_, liveTime_, livePosture_, lastStep_);
}

void SceneDocument::clearTraces() {
  trace_.clear();
  for (GhostArm& ghost : ghosts_)
    ghost.trace.clear();
}

void SceneDocument::dropTrajectory() {
  const bool had = trajectory_.has_value();
  trajectory_.reset();
  cursor_ = 0;
  playbackTime_ = 0.0;
  if (had)
    emit trajectoryChanged();
}

void SceneDocument::emitFrame() {
  // A scene edit while paused still shows its effect on the posture at once.
  if (mode_ == RunMode::Rates || (mode_ == RunMode::Live && !timer_.isActive()))
    refreshDerived();
  emit frameChanged();
}

}  // namespace redlab::gui
