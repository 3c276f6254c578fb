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
  // The scenario already holds the start posture and the planned target; the live sandbox's
  // posture and target are not part of the scene a file keeps.
  Scenario scenario = scene_.scenario;
  if (scene_.mode == RunMode::Rates) {
    VelocityExercise exercise = scenario.velocity.value_or(VelocityExercise{});
    exercise.taskRate = scene_.taskRate;
    scenario.velocity = exercise;
  }
  return scenario;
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
  setStatusNote(effects.note);
  if (effects.live) {
    // Only the live loop follows the target differently: a run on screen, or one being
    // planned, is still the scene's.
    liveOptions_ = liveStepOptions(scenario().live, liveOptions_);
    changes_ |= kSceneChanged;
    return outcome;
  }
  // Whatever was being planned was planned for the scene before this edit.
  const bool wasPlanning = planning();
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
    // A scene with a trajectory opens on its run at t = 0, paused; its warnings (or a rate
    // example's failure) stay in the status line, which otherwise gives the run's summary.
    const bool planned = mode() == RunMode::Live && openWithRun();
    if (planned)
      setRunning(false);  // paused at t = 0 even when the scene before was playing
    if (!planned)
      setStatus(mode() == RunMode::Live ? message + "\n" + waitsForPlan() : message, failed);
    else if (!scenario().warnings.empty() && !statusIsError_)
      setStatus(message, false);
    return outcome;
  }
  if (effects.arm) {
    // Joint gauges, plots, ghosts and the solvers are all sized by the joints.
    sceneReplaced();
    const std::string arm = armStatus();
    if (mode() != RunMode::Trajectory)
      setStatus(arm + "; plan a run to try it", false);
    else if (!openWithRun())
      setStatus(arm + "\n" + waitsForPlan(), false);
    return outcome;
  }
  afterEdit(effects, wasPlanning);
  return outcome;
}

bool LabSession::openWithRun() {
  if (scenario().plan.intervals > kMaxAutoReplanIntervals) {
    if (scene_.mode == RunMode::Trajectory) {
      scene_.mode = RunMode::Live;
      changes_ |= kModeChanged;
    }
    return false;
  }
  runPlan(false);
  return true;
}

void LabSession::reportUnusableScene(const std::string& problem) {
  setStatus("The scene was not changed: " + problem, true);
}

void LabSession::sceneReplaced() {
  resolver_.setSettings(withDiagnostics(settings()));
  liveOptions_ = liveStepOptions(scenario().live, liveOptions_);
  heldJoint_ = -1;
  rebuildWalls();
  clearTraces();
  liveTime_ = 0.0;
  stuck_.restart();  // the stuck watch starts again with the clock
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
  if (effects.obstacleList || effects.path || effects.start)
    changes_ |= kSceneChanged;
  if (effects.start) {
    // The explicit way to plan from where the live loop left the arm: the run is planned at
    // once (as Plan would) when it is small enough, and the status line says what changed.
    const std::string moved =
        "Start posture: now the current posture; every planned run starts from it";
    if (scenario().plan.intervals <= kMaxAutoReplanIntervals || replanAwaited) {
      runPlan(false);
      if (!planning() && trajectory() && !statusIsError_)
        setStatus(moved, false);
    } else {
      // A run on screen started elsewhere: it goes, and the new one waits for Plan.
      if (mode() == RunMode::Trajectory) {
        scene_.mode = RunMode::Live;
        changes_ |= kModeChanged;
      }
      dropTrajectory();
      setStatus(moved + "\n" + waitsForPlan(), false);
      emitFrame();
    }
    return;
  }
  const bool keepCursor = mode() == RunMode::Trajectory && trajectory().has_value();
  if (effects.plan) {
    changes_ |= kSceneChanged;
    if (mode() == RunMode::Trajectory && !replanAwaited &&
        scenario().plan.intervals > kMaxAutoReplanIntervals)
      setStatus(waitsForPlan(), false);  // the run on screen is stale and no re-plan comes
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
  } else if (effects.structure && !compare_.empty()) {
    // The ghosts run the edited scene too (new limits, tasks), from where they are.
    rebuildGhosts(true);
  }
  // A new posture means the user took the arm live; any other edit re-runs the run on screen,
  // or the one being planned, for the edited scene.
  if ((mode() == RunMode::Trajectory && trajectory()) || (replanAwaited && !effects.posture)) {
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
      (mode() == RunMode::Trajectory && trajectory() && snapshot.mode == RunMode::Trajectory) ||
      planning();
  invalidatePlanning();
  scene_ = std::move(candidate);
  setStatusNote(std::string());
  liveOptions_ = liveStepOptions(scenario().live, liveOptions_);
  if (scene_.mode == RunMode::Trajectory)
    scene_.mode = RunMode::Live;
  if (heldJoint_ >= model().dof())
    heldJoint_ = -1;
  rebuildWalls();
  dropTrajectory();
  rebuildGhosts(false);
  refreshDerived();
  changes_ |= kSceneChanged | kModeChanged;
  if (rerun) {
    runPlan(true);  // re-run: the restored scene's trajectory
  } else {
    changes_ |= kFrameChanged;
    // The status described the scene before ("Arm: 4 joints"): say what is there now.
    setStatus(armStatus(), false);
  }
  return {};
}

// ---- The clock ---------------------------------------------------------------------------

std::string LabSession::setMode(RunMode mode) {
  if (mode == scene_.mode)
    return {};
  if (mode == RunMode::Trajectory && !trajectory())
    return planning() ? std::string() : planTrajectory();  // a run on its way switches itself
  if (mode != RunMode::Trajectory)
    invalidatePlanning();  // a run landing now would take the scene back to trajectory mode
  if (scene_.mode == RunMode::Rates) {
    // Leaving rates mode: the arm starts at rest on its current end-effector position.
    scene_.target = forwardKinematics(model(), scene_.posture, scenario().problem.space);
    lastStep_ = LiveStepResult{};
  }
  if (!compare_.empty()) {
    // The table describes the arms on screen: the runs in trajectory mode, else the live arms,
    // which start again together from the live posture (the runs wait for the way back).
    if (mode == RunMode::Trajectory)
      compare_.showRunFigures();
    else if (scene_.mode == RunMode::Trajectory)
      compare_.restartLive(model(), scene_.posture, scene_.target);
    changes_ |= kComparisonChanged;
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
  if (running && mode() == RunMode::Trajectory && trajectory() &&
      cursor() >= trajectory()->size() - 1)
    setCursor(0);
  running_ = running;
  changes_ |= kRunningChanged;
}

void LabSession::setCursor(int sample) {
  if (!trajectory())
    return;
  showSample(sample);
  run_.setCursor(sample);
}

void LabSession::showSample(int sample) {
  if (mode() != RunMode::Trajectory) {
    scene_.mode = RunMode::Trajectory;
    changes_ |= kModeChanged;
  }
  run_.moveCursor(sample);
  refreshDerived();
  changes_ |= kCursorChanged | kFrameChanged;
}

EditOutcome LabSession::reset() {
  setRunning(false);
  if (mode() == RunMode::Trajectory && trajectory()) {
    setCursor(0);
    return {};
  }
  clearTraces();
  liveTime_ = 0.0;
  stuck_.restart();  // the stuck watch starts again with the clock
  lastStep_ = LiveStepResult{};
  return apply(edit::ResetScene{});
}

// ---- Internals ---------------------------------------------------------------------------

void LabSession::setStatus(std::string message, bool error) {
  status_ = std::move(message);
  statusIsError_ = error;
  statusDescribesRun_ = false;
  statusDescribesPlanning_ = false;
  changes_ |= kStatusChanged;
}

void LabSession::showRunSummary() {
  setStatus(std::string(), run_.summary().isError);
  statusDescribesRun_ = true;
}

const std::vector<RunMessage>& LabSession::runSummary() const {
  static const std::vector<RunMessage> kNone;
  return statusDescribesRun_ ? run_.summary().messages : kNone;
}

void LabSession::refreshDerived() {
  const bool playback = mode() == RunMode::Trajectory && trajectory();
  if (playback)
    shownPosture_ = trajectory()->history.q().col(cursor());
  else
    shownPosture_ = scene_.posture;
  if (mode() == RunMode::Rates)
    resolveShownRates();
  if (playback) {
    compare_.showAtCursor(model(), obstacles(), cursor(), checker_);
    resolveCursorRates();
  }
  const auto start = std::chrono::steady_clock::now();
  checker_.check(model(), shownPosture_, obstacles(), collisions_);
  timing_.collisionMicros = microsSince(start);
}

void LabSession::clearTraces() {
  trace_.clear();
  compare_.clearTraces();
}

void LabSession::dropTrajectory() {
  if (run_.drop())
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

Eigen::Vector2d LabSession::pathStart() const {
  if (trajectory())
    return plannedStart().head<2>();
  return forwardKinematics(model(), startPosture(), TaskSpace::Position).head<2>();
}

std::vector<ComparisonFigures> LabSession::comparison() const {
  return compare_.rows(methodInfo(settings().method).key);
}

void LabSession::rebuildGhosts(bool keepPostures) {
  const std::size_t capacity = session_detail::traceCapacity(liveOptions_.timeStep);
  if (scene_.compareShown) {
    compare_.rebuild(scenario(), scene_.posture, scene_.target, capacity, keepPostures);
  } else {
    Scenario alone = scenario();
    alone.variants.clear();
    compare_.rebuild(alone, scene_.posture, scene_.target, capacity, keepPostures);
  }
  changes_ |= kComparisonChanged;
}

}  // namespace redlab
