#include "redlab/session/lab_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/text/number_format.h"
#include "session_detail.h"

namespace redlab {

using session_detail::methodTitle;
using session_detail::microsSince;
using session_detail::traceCapacity;

LabSession::LabSession()
    : checker_(labCollisionOptions()), trace_(kTraceSeconds, traceCapacity(liveOptions_.timeStep)) {
  std::string error;
  EditEffects effects;
  if (!applyEdit(scene_, edit::LoadScene{defaultLabScenario()}, effects, error))
    throw std::logic_error("the built-in default scene is invalid: " + error);
  sceneReplaced();
  setStatus(
      "Drag the red target: the arm follows it. Drag an obstacle onto a link to see "
      "avoidance push it away.",
      false);
  changes_ = 0;
}

ResolverSettings LabSession::withDiagnostics(ResolverSettings settings) {
  settings.computeSingularValues = true;
  return settings;
}

Eigen::Vector3d LabSession::endEffector() const {
  return forwardKinematics(model(), shownPosture_, TaskSpace::PositionOrientation);
}

Eigen::VectorXd LabSession::jointLimitWeights() const {
  const int n = model().dof();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(n);
  const double w0 = taskWeight(SessionTask::JointLimits);
  for (int i = 0; i < n && i < shownPosture_.size(); ++i)
    if (const auto& limits = model().joints[i].limits)
      weights[i] = jointLimitWeight(shownPosture_[i], *limits, w0);
  return weights;
}

Scenario LabSession::currentScenario() const {
  Scenario scenario = scene_.scenario;
  scenario.plan.initialPosture = scene_.posture;
  scenario.plan.target = scene_.target;
  if (scene_.mode == RunMode::Rates) {
    VelocityExercise exercise = scenario.velocity.value_or(VelocityExercise{});
    exercise.taskRate = scene_.taskRate;
    scenario.velocity = exercise;
  }
  return scenario;
}

bool LabSession::anyObstacleMoving() const {
  for (const Obstacle& obstacle : obstacles())
    if (obstacle.velocity.squaredNorm() > 0.0)
      return true;
  return false;
}

// ---- Edits -------------------------------------------------------------------------------

EditOutcome LabSession::apply(const SceneEdit& edit) {
  EditOutcome outcome;
  outcome.undoText = editName(edit);
  EditEffects effects;
  if (!applyEdit(scene_, edit, effects, outcome.error)) {
    if (std::holds_alternative<edit::LoadScene>(edit))
      reportUnusableScene(outcome.error);
    return outcome;
  }
  // Whatever was being planned was planned for the scene before this edit.
  const bool wasPlanning = planning_;
  invalidatePlanning();
  if (effects.replaced) {
    sceneReplaced();
    std::string message = "Loaded " + scenario().title;
    for (const std::string& warning : scenario().warnings)
      message += "\nNote: " + warning;
    // A velocity example may be built to fail at its posture (Example 2.2 b): say so at once.
    const bool failed = mode() == RunMode::Rates && !lastStep_.ok();
    if (failed)
      message += "\n" + methodTitle(settings()) + ": " + lastStep_.message;
    setStatus(message, failed);
    return outcome;
  }
  if (effects.arm) {
    // Joint gauges, plots, ghosts and the solvers are all sized by the joints.
    sceneReplaced();
    setStatus("Arm: " + std::to_string(model().dof()) + " joints; plan a run to try it", false);
    return outcome;
  }
  afterEdit(effects, wasPlanning);
  return outcome;
}

void LabSession::reportUnusableScene(const std::string& problem) {
  setStatus("The scene was not changed: " + problem, true);
}

void LabSession::sceneReplaced() {
  resolver_.setSettings(withDiagnostics(settings()));
  heldJoint_ = -1;
  rebuildWalls();
  clearTraces();
  liveTime_ = 0.0;
  stuckSince_ = -1.0;  // the stuck watch starts again with the clock
  stuck_ = false;
  lastStep_ = LiveStepResult{};
  dropTrajectory();
  rebuildGhosts(false);
  refreshDerived();
  changes_ |= kSceneChanged | kModeChanged;
  emitFrame();
}

void LabSession::afterEdit(const EditEffects& effects, bool replanAwaited) {
  if (effects.structure) {
    resolver_.setSettings(withDiagnostics(settings()));
    lastStep_.status = SolveStatus::Ok;
    if (statusIsError_)
      setStatus(std::string(), false);
    changes_ |= kSceneChanged;
  }
  if (effects.obstacleList || effects.path)
    changes_ |= kSceneChanged;
  const bool keepCursor = mode() == RunMode::Trajectory && trajectory_.has_value();
  if (effects.plan) {
    changes_ |= kSceneChanged;
    // A shown run waits for Plan (or the run controls' pause) after a plan edit, but a run
    // being planned was asked for: it is planned again, with the new T, N, alpha.
    if (replanAwaited)
      runPlan(keepCursor);
    return;
  }
  if (effects.variants || effects.posture) {
    if (effects.posture && mode() == RunMode::Trajectory) {
      scene_.mode = RunMode::Live;
      changes_ |= kModeChanged;
    }
    if (effects.posture)
      dropTrajectory();
    // Every arm starts again together, so the figures compare like with like.
    rebuildGhosts(false);
  } else if (effects.structure && !ghosts_.empty()) {
    // The ghosts run the edited scene too (new limits, tasks), from where they are.
    rebuildGhosts(true);
  }
  // A new posture means the user took the arm live; any other edit re-runs the run on screen,
  // or the one being planned, for the edited scene.
  if ((mode() == RunMode::Trajectory && trajectory_) || (replanAwaited && !effects.posture)) {
    runPlan(keepCursor);
    return;
  }
  emitFrame();
}

std::string LabSession::restore(const SceneSnapshot& snapshot) {
  SceneSnapshot candidate = snapshot;
  try {
    rebuildScenarioProblem(candidate.scenario);
    checkPosture(candidate.scenario.problem.model, candidate.posture);
    resolver_.setSettings(withDiagnostics(candidate.scenario.problem.settings));
  } catch (const std::exception& error) {
    return error.what();
  }
  const bool rerun =
      (mode() == RunMode::Trajectory && trajectory_ && snapshot.mode == RunMode::Trajectory) ||
      planning_;
  invalidatePlanning();
  scene_ = std::move(candidate);
  if (scene_.mode == RunMode::Trajectory)
    scene_.mode = RunMode::Live;
  if (heldJoint_ >= model().dof())
    heldJoint_ = -1;
  rebuildWalls();
  dropTrajectory();
  rebuildGhosts(false);
  refreshDerived();
  changes_ |= kSceneChanged | kModeChanged;
  if (rerun)
    runPlan(true);  // re-run: the restored scene's trajectory
  else
    changes_ |= kFrameChanged;
  return {};
}

std::string LabSession::setLiveOptions(const LiveStepOptions& options) {
  try {
    checkLiveStepOptions(options);
  } catch (const std::exception& error) {
    return error.what();
  }
  liveOptions_ = options;
  changes_ |= kSceneChanged;
  return {};
}

std::string LabSession::holdJoint(int joint) {
  if (joint < 0 || joint >= model().dof())
    return "joint " + std::to_string(joint + 1) + ": no such joint";
  heldJoint_ = joint;
  return {};
}

// ---- The clock ---------------------------------------------------------------------------

std::string LabSession::setMode(RunMode mode) {
  if (mode == scene_.mode)
    return {};
  if (mode == RunMode::Trajectory && !trajectory_)
    return planning_ ? std::string() : planTrajectory();  // a run on its way switches itself
  if (mode != RunMode::Trajectory)
    invalidatePlanning();  // a run landing now would take the scene back to trajectory mode
  if (scene_.mode == RunMode::Rates) {
    // Leaving rates mode: the arm starts at rest on its current end-effector position.
    scene_.target = forwardKinematics(model(), scene_.posture, scenario().problem.space);
    lastStep_ = LiveStepResult{};
  }
  scene_.mode = mode;
  refreshDerived();
  changes_ |= kModeChanged;
  emitFrame();
  return {};
}

void LabSession::setRunning(bool running) {
  if (running == running_)
    return;
  if (running && mode() == RunMode::Trajectory && trajectory_ && cursor_ >= trajectory_->size() - 1)
    setCursor(0);
  running_ = running;
  changes_ |= kRunningChanged;
}

void LabSession::step(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0)
    return;  // a frame of no time (or of nonsense) changes nothing
  try {
    if (mode() == RunMode::Rates) {
      refreshDerived();
      changes_ |= kFrameChanged;
      return;
    }
    if (mode() == RunMode::Live) {
      liveFrame(dt);
      return;
    }
    if (!trajectory_)
      return;
    // Real-time playback: the timeline advances dt of the run's time per frame.
    const double interval = scenario().plan.period / scenario().plan.intervals;
    const int last = trajectory_->size() - 1;
    playbackTime_ += dt;
    const int next = std::min(last, static_cast<int>(std::floor(playbackTime_ / interval + 1e-9)));
    showSample(next);
    if (next >= last)
      setRunning(false);
  } catch (const std::exception& error) {
    // Nothing in a frame should throw for a scene that passed its edits' checks; if something
    // does, the clock stops and the status line says what, instead of the program ending.
    setRunning(false);
    setStatus(std::string("The frame failed and the clock was stopped: ") + error.what(), true);
  }
}

void LabSession::liveFrame(double dt) {
  if (anyObstacleMoving()) {
    // Box2D moves the obstacles; every arm's avoidance task sees where they are and how fast
    // they go at its next evaluation (Eq. 2.106). Nothing is rebuilt.
    motion_->step(scene_.scenario.obstacles, dt);
  }
  LiveStepOptions options = liveOptions_;
  options.timeStep = dt;
  const auto start = std::chrono::steady_clock::now();
  try {
    liveStep(scenario().problem, obstacles(), resolver_, options, scene_.target, scene_.posture,
             lastStep_, heldJoint_);
  } catch (const std::invalid_argument& error) {
    // Sizes that do not fit the method (e.g. the augmented method without n - m task rows).
    lastStep_.status = SolveStatus::InvalidInput;
    lastStep_.message = error.what();
  }
  timing_.solverMicros = microsSince(start);
  liveTime_ += dt;
  const bool stuck = updateStuck();
  if (!lastStep_.ok()) {
    std::string message = methodTitle(settings()) + ": " + lastStep_.message +
                          " (the posture is kept)" + augmentedRowsHint();
    if (message != status_)
      setStatus(std::move(message), true);
  } else if (jointsOutsideLimits(model(), scene_.posture) > 0) {
    std::string message = outsideRangeMessage();
    if (message != status_)
      setStatus(std::move(message), true);
  } else if (stuck) {
    // Written when the arm comes to rest and once a second after (the distance changes
    // slowly), not every frame.
    if (liveTime_ - stuckReported_ >= session_detail::kStuckSeconds) {
      stuckReported_ = liveTime_;
      std::string message = stuckMessage();
      if (message != status_)
        setStatus(std::move(message), true);
    }
  } else if (statusIsError_) {
    setStatus(std::string(), false);
  }
  refreshDerived();
  ++liveFrames_;
  if (!ghosts_.empty()) {
    accumulateFigures(mainFigures_, scene_.posture, lastStep_, collisions_, timing_.solverMicros);
    stepGhosts(options);
  }
  trace_.append(liveTime_, scene_.posture, lastStep_);
  changes_ |= kFrameChanged;
}

std::string LabSession::planTrajectory() {
  return runPlan(false);
}

std::string LabSession::runPlan(bool keepCursor) {
  invalidatePlanning();  // an older job in flight is superseded by this one
  PlanJob job = preparePlan(keepCursor);
  if (!planRunner_ || job.totalSteps() < handOverFromSteps_)
    return acceptPlan(runPlanJob(job));
  try {
    // The checks that need no run answer at once, as they do for a run made in the call.
    checkPlan(job.problem, job.plan);
    checkHistoryBudget(job.problem, job.plan, job.obstacles, kHistoryBudgetBytes);
  } catch (const std::exception& error) {
    setStatus(std::string("No trajectory: ") + error.what(), true);
    return error.what();
  }
  planning_ = true;
  planningSteps_ = job.totalSteps();
  changes_ |= kPlanningChanged;
  setStatus("Planning " + std::to_string(planningSteps_) + " steps...", false);
  statusDescribesPlanning_ = true;
  planRunner_(std::move(job));
  return {};
}

void LabSession::setPlanRunner(std::function<void(PlanJob)> runner, long long handOverFromSteps) {
  planRunner_ = std::move(runner);
  handOverFromSteps_ = handOverFromSteps;
}

PlanJob LabSession::preparePlan(bool keepCursor) const {
  PlanJob job;
  job.problem = scenario().problem;
  job.plan = scenario().plan;
  job.plan.initialPosture = scene_.posture;
  job.plan.target = scene_.target;
  job.obstacles = obstacles();
  if (!ghosts_.empty()) {
    // The scene's run and every ghost's come from the same comparison the CLI and the tests
    // use, so the table's figures are the core's.
    job.variants.push_back(
        {std::string("scene: ") + methodInfo(settings().method).key, scenario().problem});
    for (const GhostArm& ghost : ghosts_)
      job.variants.push_back({ghost.label, ghost.problem});
  }
  job.collisionOptions = labCollisionOptions();
  job.keepCursor = keepCursor;
  job.generation = planGeneration_;
  return job;
}

std::string LabSession::acceptPlan(PlanOutcome outcome) {
  if (outcome.generation != planGeneration_)
    return "the scene changed while the run was planned: that run was dropped";
  if (planning_) {
    planning_ = false;
    changes_ |= kPlanningChanged;
  }
  if (outcome.cancelled) {
    setStatus("Planning cancelled", false);
    return "planning cancelled";
  }
  if (!outcome.error.empty()) {
    setStatus("No trajectory: " + outcome.error, true);
    return outcome.error;
  }
  if (outcome.run.size() == 0) {
    setStatus("No trajectory: the method failed at the first step", true);
    return "the method failed at the first step";
  }
  if (!outcome.rows.empty()) {
    // The job had the scene's variant first, then one per ghost, as the ghosts are now: the
    // generation would have changed with them.
    if (outcome.rows.size() != ghosts_.size() + 1 ||
        outcome.variantRuns.size() != outcome.rows.size())
      return "the compare variants changed while the run was planned: that run was dropped";
    mainFigures_ = outcome.rows.front();
    for (std::size_t i = 0; i < ghosts_.size(); ++i) {
      ghosts_[i].figures = outcome.rows[i + 1];
      if (outcome.variantRuns[i + 1].size() > 0)
        ghosts_[i].run = std::move(outcome.variantRuns[i + 1]);
      else
        ghosts_[i].run.reset();
    }
    changes_ |= kComparisonChanged;
  }
  const TrajectoryPlan& plan = outcome.plan;
  const bool modeChanges = mode() != RunMode::Trajectory;
  trajectory_ = std::move(outcome.run);
  plannedStart_ = trajectory_->history.x().col(0);
  describePlannedPath(plan, trajectory_->goal);
  scene_.mode = RunMode::Trajectory;
  cursor_ = outcome.keepCursor ? std::min(cursor_, trajectory_->size() - 1) : 0;
  playbackTime_ = trajectory_->history.time(cursor_);
  const TrajectoryResult& run = *trajectory_;
  const bool line = plan.path.type == PathType::Line;
  std::string summary = "Trajectory of " + std::to_string(run.size() - 1) +
                        " steps (T = " + formatNumber(plan.period) +
                        ", N = " + std::to_string(plan.intervals) +
                        (line ? ", alpha = " + formatNumber(plan.deceleration)
                              : std::string(", ") + pathTypeKey(plan.path.type) +
                                    ", K_p = " + formatNumber(plan.pathGain)) +
                        "): ";
  if (run.failed) {
    summary += "the method failed: " + run.message;
  } else if (!line && run.size() > 0) {
    // A path is followed with a lag of about |x-dot_d| / K_p: the end is not the lesson, the
    // largest distance from x_d(t) is.
    summary += "largest path error " +
               formatFixed(1e3 * run.history.pathDeviation().maxCoeff(), 1) + " mm, ended " +
               formatFixed(1e3 * run.residual, 1) + " mm from the path's end";
  } else if (run.reachedTarget)
    summary += "reached the target, residual " + formatFixed(1e3 * run.residual, 3) + " mm";
  else
    summary += "did NOT reach the target, residual " + formatFixed(1e3 * run.residual, 1) + " mm";
  if (plan.path.type == PathType::Polyline && !run.failed && run.size() > 0 &&
      (plan.path.points.back() - plannedStart_.head<2>()).norm() <= kClosedPathGap) {
    // A closed polyline is one cycle: the same question as a circle's.
    summary += "; closed path: drift |q(T) - q_1| " +
               formatNumber((run.finalPosture() - run.history.q().col(0)).norm());
  }
  if (run.history.recordsSaturation()) {
    // sns: a scale below 1 slowed the task to keep the joint rates in their box.
    const SaturationTally tally = tallySaturation(run.history);
    summary += "; task scale s >= " + formatFixed(tally.minTaskScale, 3) + " (" +
               std::to_string(tally.scaledSteps) + " steps slowed)";
  }
  const std::vector<Eigen::VectorXd> cycles = cyclePostures();
  if (!cycles.empty()) {
    // The lesson of a closed path: does q come back after each cycle?
    summary += "; drift |q - q_1| per cycle:";
    for (const Eigen::VectorXd& q : cycles)
      summary += " " + formatNumber((q - trajectory_->history.q().col(0)).norm());
  }
  setStatus(summary, run.failed || (line && !run.reachedTarget));
  statusDescribesRun_ = true;
  refreshDerived();
  changes_ |= kTrajectoryChanged | kCursorChanged | kFrameChanged;
  if (modeChanges)
    changes_ |= kModeChanged;
  return {};
}

void LabSession::cancelPlanning() {
  if (!planning_)
    return;
  invalidatePlanning();
  setStatus("Planning cancelled", false);
}

void LabSession::invalidatePlanning() {
  ++planGeneration_;
  if (!planning_)
    return;
  planning_ = false;
  changes_ |= kPlanningChanged;
  if (statusDescribesPlanning_)
    setStatus(std::string(), false);
}

void LabSession::setCursor(int sample) {
  if (!trajectory_)
    return;
  showSample(sample);
  playbackTime_ = trajectory_->history.time(cursor_);
}

void LabSession::showSample(int sample) {
  const int clamped = std::clamp(sample, 0, trajectory_->size() - 1);
  if (mode() != RunMode::Trajectory) {
    scene_.mode = RunMode::Trajectory;
    changes_ |= kModeChanged;
  }
  cursor_ = clamped;
  refreshDerived();
  changes_ |= kCursorChanged | kFrameChanged;
}

EditOutcome LabSession::reset() {
  setRunning(false);
  if (mode() == RunMode::Trajectory && trajectory_) {
    setCursor(0);
    return {};
  }
  clearTraces();
  liveTime_ = 0.0;
  stuckSince_ = -1.0;  // the stuck watch starts again with the clock
  stuck_ = false;
  lastStep_ = LiveStepResult{};
  return apply(edit::ResetScene{});
}

// ---- Internals ---------------------------------------------------------------------------

bool LabSession::updateStuck() {
  using session_detail::kStuckDistance;
  const bool watching = lastStep_.ok() && lastStep_.x.size() >= 2 && lastStep_.error.size() >= 2;
  // The step's x and error are those before it: a frame late, which a one-second watch
  // does not notice, and nothing to compute.
  if (!watching || lastStep_.error.head<2>().norm() < kStuckDistance || stuckSince_ < 0.0 ||
      (lastStep_.x.head<2>() - stuckAnchor_).norm() >= kStuckDistance) {
    if (watching)
      stuckAnchor_ = lastStep_.x.head<2>();
    stuckSince_ = watching ? liveTime_ : -1.0;
    stuck_ = false;
    return false;
  }
  if (!stuck_ && liveTime_ - stuckSince_ >= session_detail::kStuckSeconds) {
    stuck_ = true;
    stuckReported_ = -std::numeric_limits<double>::infinity();
  }
  return stuck_;
}

void LabSession::setStatus(std::string message, bool error) {
  status_ = std::move(message);
  statusIsError_ = error;
  statusDescribesRun_ = false;
  statusDescribesPlanning_ = false;
  changes_ |= kStatusChanged;
}

void LabSession::rebuildWalls() {
  // Walls for moving obstacles: a square half again as wide as the arm's reach.
  double reach = std::max(0.5, model().totalLength());
  for (const Joint& joint : model().joints)
    if (joint.type == JointType::Prismatic && joint.limits && std::isfinite(joint.limits->upper))
      reach += std::max(0.0, joint.limits->upper);
  const double half = 1.5 * reach + 0.5;
  motion_ = std::make_unique<ObstacleMotion>(Eigen::Vector2d::Constant(-half),
                                             Eigen::Vector2d::Constant(half));
}

void LabSession::refreshDerived() {
  if (mode() == RunMode::Trajectory && trajectory_)
    shownPosture_ = trajectory_->history.q().col(cursor_);
  else
    shownPosture_ = scene_.posture;
  if (mode() == RunMode::Rates)
    resolveShownRates();
  if (mode() == RunMode::Trajectory && trajectory_) {
    showGhostsAtCursor();
    resolveCursorRates();
  }
  const auto start = std::chrono::steady_clock::now();
  checker_.check(model(), shownPosture_, obstacles(), collisions_);
  timing_.collisionMicros = microsSince(start);
}

void LabSession::resolveShownRates() {
  const auto start = std::chrono::steady_clock::now();
  lastStep_.x = forwardKinematics(model(), shownPosture_, scenario().problem.space);
  lastStep_.error = Eigen::VectorXd::Zero(lastStep_.x.size());
  lastStep_.plannedVelocity = scene_.taskRate;
  lastStep_.rateScale = 1.0;
  try {
    // wln's weights and the sns box at the posture shown, with no step length, as `rates`.
    if (methodInfo(settings().method).usesJointLimits) {
      resolver_.restartSteps();
      resolver_.beginStep(model(), shownPosture_, 0.0);
    }
    resolveRates(scenario().problem, obstacles(), resolver_, shownPosture_, scene_.taskRate,
                 lastStep_.rates);
    lastStep_.status = lastStep_.rates.resolution.status;
    lastStep_.message = lastStep_.rates.resolution.message;
  } catch (const std::invalid_argument& error) {
    lastStep_.status = SolveStatus::InvalidInput;
    lastStep_.message = error.what();
  }
  lastStep_.jointRates = lastStep_.ok() ? lastStep_.rates.resolution.jointRates
                                        : Eigen::VectorXd::Zero(shownPosture_.size());
  timing_.solverMicros = microsSince(start);
  const std::string message =
      lastStep_.ok() ? std::string()
                     : methodTitle(settings()) + ": " + lastStep_.message + augmentedRowsHint();
  if (message != status_ && (!message.empty() || statusIsError_))
    setStatus(message, !message.empty());
}

const RateStep& LabSession::shownRates() const {
  return mode() == RunMode::Trajectory && trajectory_ ? cursorRates_ : lastStep_.rates;
}

void LabSession::resolveCursorRates() {
  // The run's own step at this sample, evaluated again: the history keeps only the figures
  // of each step, and none at the last instant, where the tasks' weights are still those of
  // the final posture.
  cursorRate_ = trajectory_->history.plannedVelocity().col(cursor_);
  try {
    // wln and sns read the step: the run's own step at the cursor, not the last one solved.
    beginRecordedStep(resolver_, model(), trajectory_->history, cursor_);
    resolveRates(scenario().problem, obstacles(), resolver_, shownPosture_, cursorRate_,
                 cursorRates_);
  } catch (const std::invalid_argument& error) {
    // Nothing of this sample is known, so no task may look active.
    cursorRates_.blocks.clear();
    cursorRates_.extra = TaskBlock{};
    cursorRates_.resolution.status = SolveStatus::InvalidInput;
    cursorRates_.resolution.message = error.what();
  }
}

void LabSession::clearTraces() {
  trace_.clear();
  for (GhostArm& ghost : ghosts_)
    ghost.trace.clear();
}

void LabSession::dropTrajectory() {
  const bool had = trajectory_.has_value();
  trajectory_.reset();
  plannedPath_.clear();
  plannedReference_.reset();
  plannedCycles_ = 0;
  cursor_ = 0;
  playbackTime_ = 0.0;
  if (had)
    changes_ |= kTrajectoryChanged;
  // The run's summary would now describe a run that is gone.
  if (statusDescribesRun_)
    setStatus(std::string(), false);
}

void LabSession::emitFrame() {
  // A scene edit while paused still shows its effect on the posture at once.
  if (mode() == RunMode::Rates || (mode() == RunMode::Live && !running_))
    refreshDerived();
  changes_ |= kFrameChanged;
}

void LabSession::describePlannedPath(const TrajectoryPlan& plan, const Eigen::Vector2d& goal) {
  plannedPath_.clear();
  plannedReference_.reset();
  plannedCycles_ = 0;
  if (plan.path.type == PathType::Line) {
    plannedTarget_ = plan.target;
    return;
  }
  plannedTarget_ = goal;
  const Eigen::Vector2d start = plannedStart_.head<2>();
  plannedReference_.emplace(plan.path, start, plan.period);
  plannedPath_ = pathOutline(plan.path, start);
  if (plan.path.type == PathType::Circle)
    plannedCycles_ = plan.path.cycles;
}

Eigen::Vector2d LabSession::pathStart() const {
  if (trajectory_)
    return plannedStart_.head<2>();
  return forwardKinematics(model(), scene_.posture, TaskSpace::Position).head<2>();
}

std::optional<Eigen::Vector2d> LabSession::desiredPositionAtCursor() const {
  if (!plannedReference_ || !trajectory_)
    return std::nullopt;
  return plannedReference_->position(trajectory_->history.time(cursor_));
}

std::vector<Eigen::VectorXd> LabSession::cyclePostures() const {
  std::vector<Eigen::VectorXd> postures;
  if (plannedCycles_ < 1 || !trajectory_)
    return postures;
  const int steps = trajectory_->size();  // N + 1 recorded samples when the run completed
  const int intervals = steps - 1;
  if (trajectory_->failed || trajectory_->cancelled || intervals % plannedCycles_ != 0)
    return postures;
  for (int c = 1; c <= plannedCycles_; ++c)
    postures.push_back(trajectory_->history.q().col(c * intervals / plannedCycles_));
  return postures;
}

}  // namespace redlab
