#pragma once
/// \file
/// The one owner of the scene in the desktop app, as a thin Qt adapter over the core's
/// LabSession (redlab/session/lab_session.h), which holds everything the app does between
/// frames. The document forwards each request to the session as one SceneEdit, turns what the
/// session reports changed into signals, and runs the frame timer.
///
/// Widgets never change the scene themselves: they call the request methods below (directly or
/// through signals wired by MainWindow) and redraw from the signals. Every request either
/// applies completely or leaves the scene untouched and returns a message that names the field
/// and the problem.
///
/// A long plan (Example 2.9 with N up to 10^7) runs on a worker thread: the session hands the
/// job over (LabSession::setPlanRunner), the window goes on, and the outcome comes back to the
/// GUI thread through a queued call. One job runs at a time; a newer one cancels it and starts
/// when it has ended. The worker touches only its copy of the job and two atomics.

#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"
#include "redlab/session/lesson_state.h"

namespace redlab::gui {

// The session's plain types under the names the widgets (and moc, which qualifies them) use.
using redlab::FrameTiming;
using redlab::GhostArm;
using redlab::LiveTrace;
using redlab::RunMode;
using redlab::SceneSnapshot;
using redlab::TraceSample;
/// The panels' name for the switchable tasks.
using SceneTask = SessionTask;

class SceneDocument : public QObject {
  Q_OBJECT

 public:
  static constexpr double kTraceSeconds = redlab::kTraceSeconds;
  static constexpr int kMaxIntervals = kMaxLabIntervals;
  static constexpr double kLinkThickness = kLabLinkThickness;

  /// Plans of fewer steps than this (over all arms, PlanJob::totalSteps()) run inside the
  /// call: they take a fraction of a second, need no thread, and are there when it returns.
  static constexpr long long kStepsPlannedInTheCall = 200'000;

  explicit SceneDocument(QObject* parent = nullptr);
  /// Cancels a plan in flight and waits for its thread: none outlives the document.
  ~SceneDocument() override;

  static CollisionCheckOptions collisionOptions() { return labCollisionOptions(); }
  static Scenario defaultScenario() { return defaultLabScenario(); }

  // ---- Reading: the session's queries (lab_session.h documents each) --------------------
  const LabSession& session() const { return session_; }
  const Scenario& scenario() const { return session_.scenario(); }
  const ArmModel& model() const { return session_.model(); }
  const ResolverSettings& settings() const { return session_.settings(); }
  const std::vector<Obstacle>& obstacles() const { return session_.obstacles(); }
  const Eigen::VectorXd& posture() const { return session_.posture(); }
  /// The target of the mode (LabSession::target()); the start posture and the planned and
  /// live targets are the session's.
  const Eigen::VectorXd& target() const { return session_.target(); }
  const Eigen::VectorXd& taskRate() const { return session_.taskRate(); }
  Eigen::Vector3d endEffector() const { return session_.endEffector(); }
  RunMode mode() const { return session_.mode(); }
  bool running() const { return session_.running(); }
  bool taskEnabled(SceneTask task) const { return session_.taskEnabled(task); }
  double taskWeight(SceneTask task) const { return session_.taskWeight(task); }
  CriticalPointRule criticalPointRule() const { return session_.criticalPointRule(); }
  double recoveryGain(SceneTask task) const { return session_.recoveryGain(task); }
  const LiveStepOptions& liveOptions() const { return session_.liveOptions(); }
  const LiveStepResult& lastStep() const { return session_.lastStep(); }
  const CollisionReport& collisions() const { return session_.collisions(); }
  const LiveTrace& trace() const { return session_.trace(); }
  double liveTime() const { return session_.liveTime(); }
  const std::optional<TrajectoryResult>& trajectory() const { return session_.trajectory(); }
  const Eigen::VectorXd& plannedStart() const { return session_.plannedStart(); }
  const Eigen::VectorXd& plannedTarget() const { return session_.plannedTarget(); }
  int cursor() const { return session_.cursor(); }
  /// The status line: the session's text, or the run's summary worded (RunSummaryText).
  QString statusMessage() const;
  bool statusIsError() const { return session_.statusIsError(); }
  const FrameTiming& timing() const { return session_.timing(); }
  const std::vector<GhostArm>& ghosts() const { return session_.ghosts(); }
  std::vector<ComparisonFigures> comparison() const { return session_.comparison(); }
  const ObstacleMotion& obstacleMotion() const { return session_.obstacleMotion(); }
  bool anyObstacleMoving() const { return session_.anyObstacleMoving(); }
  Eigen::VectorXd jointLimitWeights() const { return session_.jointLimitWeights(); }
  const SceneSnapshot& snapshot() const { return session_.snapshot(); }
  Scenario currentScenario() const { return session_.currentScenario(); }
  /// True while a plan runs on the worker thread (LabSession::planning()).
  bool planning() const { return session_.planning(); }
  /// Steps the plan in flight has recorded so far, over all its arms (0 when none).
  long long planStepsDone() const;
  /// Steps the plan in flight will record in all (0 when none).
  long long planStepsTotal() const { return session_.planningSteps(); }
  /// The scene as it was just before the last edit that edited() reported (for undo); kept
  /// only while something is connected to edited().
  const SceneSnapshot& beforeLastEdit() const { return beforeLastEdit_; }

  // ---- Requests: each is one SceneEdit (scene_edit.h) -----------------------------------
  /// Applies any edit; the named requests below are shorthands for the panels.
  QString request(const SceneEdit& edit);
  /// Brings back a snapshot (undo and redo); not reported as an edit.
  QString restore(const SceneSnapshot& snapshot);
  QString loadScenario(const Scenario& scenario) { return request(edit::LoadScene{scenario}); }
  /// Reads a scenario file (or a built-in one, ":/scenarios/..."); on failure the scene is
  /// untouched and the message says why.
  QString loadScenarioFile(const QString& path);
  QString setTarget(const Eigen::Vector2d& position) { return request(edit::MoveTarget{position}); }
  QString setTargetOrientation(double phi) { return request(edit::TurnTarget{phi}); }
  QString setTaskRate(const Eigen::Vector2d& velocity) {
    return request(edit::SetTaskRate{velocity});
  }
  QString setPosture(const Eigen::VectorXd& q) { return request(edit::SetPosture{q}); }
  /// A pose drag's value of one joint, clamped to its limits.
  QString setJointValue(int joint, double value) {
    return request(edit::SetJointValue{joint, value});
  }
  /// Holds a joint still in the live step while its link is dragged (LabSession::holdJoint);
  /// not an edit.
  QString holdJoint(int joint) { return QString::fromStdString(session_.holdJoint(joint)); }
  void releaseJoint() { session_.releaseJoint(); }
  QString moveObstacle(int index, const Eigen::Vector2d& centre) {
    return request(edit::MoveObstacle{index, centre});
  }
  QString setObstacleRadius(int index, double radius) {
    return request(edit::ResizeObstacle{index, radius});
  }
  QString setObstacleVelocity(int index, const Eigen::Vector2d& velocity) {
    return request(edit::SetObstacleVelocity{index, velocity});
  }
  /// Adds an obstacle guarding every link; returns its index through `index` when given.
  QString addObstacle(const Eigen::Vector2d& centre, double radius, int* index = nullptr);
  QString removeObstacle(int index) { return request(edit::RemoveObstacle{index}); }
  QString setJointLimits(int joint, const std::optional<JointLimits>& limits) {
    return request(edit::SetJointLimits{joint, limits});
  }
  /// The arm editor's arm: joints added, removed or changed (scenarioWithArm()).
  QString setArm(const ArmModel& arm) { return request(edit::SetArm{arm}); }
  /// The fixed length of one link (0-based), the rest of the arm as it is.
  QString setLinkLength(int joint, double length);
  /// The run's path; from live or rates mode the app then plans it, since a path is only
  /// followed by a planned run. `fitToReach`: a circle that leaves the reach is shrunk to the
  /// largest that fits (edit::SetPath), and the status says so.
  QString setPath(const TrajectoryPath& path, bool fitToReach = false);
  QString setMethod(Method method) { return request(edit::SetMethod{method}); }
  QString setSettings(const ResolverSettings& settings) {
    return request(edit::SetSettings{settings});
  }
  QString setTaskEnabled(SceneTask task, bool enabled) {
    return request(edit::SetTaskEnabled{task, enabled});
  }
  QString setTaskWeight(SceneTask task, double weight) {
    return request(edit::SetTaskWeight{task, weight});
  }
  QString setCriticalPointRule(CriticalPointRule rule) {
    return request(edit::SetCriticalPointRule{rule});
  }
  /// k_q of the joint-limit task or k_r of the obstacle task.
  QString setRecoveryGain(SceneTask task, double gain) {
    return request(edit::SetRecoveryGain{task, gain});
  }
  QString setCostParameters(double p, double stepGain) {
    return request(edit::SetCostParameters{p, stepGain});
  }
  QString setPlan(double period, int intervals, double deceleration, Integrator integrator) {
    return request(edit::SetPlan{period, intervals, deceleration, integrator});
  }
  /// Compare mode: adds the scene's current method and parameters as a variant (at most 4).
  QString addVariant(const QString& label) {
    return request(edit::AddVariant{label.toStdString()});
  }
  QString removeVariant(int index) { return request(edit::RemoveVariant{index}); }
  /// The live loop's options: K and the speed limit as one edit of the scene (undoable, saved
  /// in the file's live section), the frame's dt and the other limits as the app's.
  QString setLiveOptions(const LiveStepOptions& options);

  // ---- Running ---------------------------------------------------------------------------
  QString setMode(RunMode mode);
  /// Starts or stops the fixed-timestep timer that calls step().
  void setRunning(bool running);
  /// One frame (the timer's, or a test's).
  void step();
  /// Plans Sec. 2.3; a long plan returns at once with planning() true, and its run (or why
  /// there is none) arrives later with trajectoryChanged() and statusChanged().
  QString planTrajectory();
  /// Asks the plan in flight to stop; the status then says "Planning cancelled" and no run is
  /// installed. It only raises the worker's flag: the session hears of it when the worker has
  /// stopped (on the GUI thread). Nothing while not planning.
  void cancelPlanning();
  void setCursor(int sample);
  void stepCursor(int delta);
  /// Back to the start: the cursor to 0 in trajectory mode, the scenario's initial posture live.
  void reset();
  /// Run > Plan from the current posture: the start posture becomes the live posture (one
  /// undoable edit, edit::StartFromLivePosture) and the run is planned from it.
  QString planFromCurrentPosture() { return request(edit::StartFromLivePosture{}); }
  /// Shows the state of a lesson step of `scene`, the scenario as it was opened
  /// (applyLessonState(), redlab/session/lesson_state.h). Not an edit: it reaches no undo
  /// history. Returns why not, or empty.
  QString showLessonState(const Scenario& scene, const LessonState& state);
  /// The trajectory cursor at the sample nearest `time` (s), for a step whose run landed late.
  QString showLessonTime(double time);

 signals:
  /// The structure changed: arm, limits, obstacles, tasks, method or parameters.
  void sceneChanged();
  /// A request changed the scene; `undoText` names the edit. Not emitted by step() or restore().
  void edited(const QString& undoText);
  /// The posture, target, collision report or live trace changed (every frame while running).
  void frameChanged();
  /// A new trajectory was planned or the old one was dropped.
  void trajectoryChanged();
  /// Variants were added, removed or restarted.
  void comparisonChanged();
  void cursorChanged(int sample);
  void modeChanged(RunMode mode);
  void runningChanged(bool running);
  void statusChanged();
  /// A plan started or ended on the worker thread (planning()).
  void planningChanged(bool planning);

 private:
  /// Emits the signals for what the session reports changed, in a fixed order, and keeps the
  /// timer in step with the session's clock.
  void publish();
  QString reported(const EditOutcome& outcome, SceneSnapshot before);
  /// The session's plan runner: starts the job, or queues it behind the one in flight, which
  /// it cancels.
  void handOut(PlanJob job);
  void startWorker(PlanJob job);
  /// On the GUI thread, once the worker has produced `outcome`.
  void workerFinished(PlanOutcome outcome);
  /// Stops work the session no longer awaits (its scene changed and nothing replaced it).
  void dropUnwantedWork();

  /// The job on the worker thread, its flags and its thread; defined in the .cpp.
  struct Worker;
  std::unique_ptr<Worker> worker_;
  /// The job to start when the cancelled one in flight has ended.
  std::optional<PlanJob> nextJob_;
  LabSession session_;
  SceneSnapshot beforeLastEdit_;
  QTimer timer_;
};

}  // namespace redlab::gui
