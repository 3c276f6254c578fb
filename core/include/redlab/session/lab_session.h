#pragma once
/// \file
/// The lab session: everything the desktop app does between two frames, as plain C++ that is
/// tested without Qt. It owns the scene (scenario, live posture, target, x-dot), the mode and
/// its clock, and composes the parts that act on it: the live step with its stuck watch
/// (stuck_watch.h) and traces, the planned run and its playback (planned_run.h, with the run's
/// report and summary), the compare-mode ghosts (compare_arms.h), moving obstacles (Box2D) and
/// the collision check of every frame. It says nothing in finished sentences about a run: the
/// run's summary is structured (run_summary.h), for the front end to word.
///
/// A front end changes the scene only through apply() (one SceneEdit at a time), moves the
/// clock with step(), and draws from the const queries. After any call, takeChanges() says
/// which parts of the picture changed, so the Qt document can turn them into signals.
///
/// Planning can leave the session: with a plan runner (setPlanRunner()), a long run is handed
/// out as a PlanJob (plan_job.h) for a worker thread, the session goes on (live mode, edits)
/// and the front end brings the outcome back with acceptPlan(). Every change that would make
/// the outcome describe another scene bumps a generation number, and an outcome of an older
/// generation is dropped. Without a runner every plan runs at once, inside the call.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/collision_check.h"
#include "redlab/environment/obstacle_motion.h"
#include "redlab/motion/comparison.h"
#include "redlab/motion/live_step.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/run_summary.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/compare_arms.h"
#include "redlab/session/ghost_arm.h"
#include "redlab/session/live_trace.h"
#include "redlab/session/plan_job.h"
#include "redlab/session/planned_run.h"
#include "redlab/session/scene_edit.h"
#include "redlab/session/scene_editor.h"
#include "redlab/session/session_types.h"
#include "redlab/session/stuck_watch.h"

namespace redlab {

/// What a call changed, as bits for takeChanges().
enum SessionChange : unsigned {
  kSceneChanged = 1u << 0,       ///< Arm, limits, obstacle list, tasks, method or parameters.
  kModeChanged = 1u << 1,        ///< mode()
  kTrajectoryChanged = 1u << 2,  ///< A run was planned or dropped.
  kComparisonChanged = 1u << 3,  ///< Ghosts added, removed or restarted.
  kCursorChanged = 1u << 4,      ///< cursor()
  kFrameChanged = 1u << 5,     ///< Posture, target, collisions, traces (every frame while running).
  kStatusChanged = 1u << 6,    ///< status()
  kRunningChanged = 1u << 7,   ///< running()
  kPlanningChanged = 1u << 8,  ///< planning()
};

class LabSession {
 public:
  /// Opens on defaultLabScenario() with a hint in the status line.
  LabSession();
  LabSession(const LabSession&) = delete;
  LabSession& operator=(const LabSession&) = delete;

  // ---- The scene ---------------------------------------------------------------------
  const Scenario& scenario() const { return scene_.scenario; }
  const ArmModel& model() const { return scene_.scenario.problem.model; }
  const ResolverSettings& settings() const { return scene_.scenario.problem.settings; }
  const std::vector<Obstacle>& obstacles() const { return scene_.scenario.obstacles; }
  /// The posture on screen: the live posture, or the trajectory's posture at the cursor.
  const Eigen::VectorXd& posture() const { return shownPosture_; }
  /// The live posture: where the live sandbox stands. It starts at startPosture() on every
  /// new scene and never moves it (edit::StartFromLivePosture does, on request).
  const Eigen::VectorXd& livePosture() const { return scene_.posture; }
  /// The scene's start posture q_1, the scenario's initial_posture: every planned run starts
  /// from it at t = 0, whatever the live loop did, and a saved file keeps it.
  const Eigen::VectorXd& startPosture() const { return scene_.scenario.plan.initialPosture; }
  /// The scene's planned x^d, the scenario's target (for a path other than a line, where the
  /// path ends): what a run goes to and a saved file keeps.
  const Eigen::VectorXd& sceneTarget() const { return scene_.scenario.plan.target; }
  /// The live target: what the live sandbox follows (a drag in live mode moves it alone).
  const Eigen::VectorXd& liveTarget() const { return scene_.target; }
  /// The target of the mode (m entries of the task space): sceneTarget() in trajectory mode,
  /// liveTarget() in live and rates modes. A target drag moves this one.
  const Eigen::VectorXd& target() const {
    return mode() == RunMode::Trajectory ? sceneTarget() : liveTarget();
  }
  /// The desired end-effector rate x-dot of rates mode (m entries).
  const Eigen::VectorXd& taskRate() const { return scene_.taskRate; }
  /// End-effector position and orientation [x, y, phi] of the posture on screen.
  Eigen::Vector3d endEffector() const;
  RunMode mode() const { return scene_.mode; }
  bool running() const { return running_; }
  bool taskEnabled(SessionTask task) const { return redlab::taskEnabled(scenario(), task); }
  /// W_c of orientation/obstacles, W_0 of joint limits (the default while the task is off).
  double taskWeight(SessionTask task) const { return redlab::taskWeight(scenario(), task); }
  CriticalPointRule criticalPointRule() const { return redlab::criticalPointRule(scenario()); }
  double recoveryGain(SessionTask task) const { return redlab::recoveryGain(scenario(), task); }
  /// Weight of Eq. 2.74 of each joint at the posture on screen (0 where it has no limits).
  Eigen::VectorXd jointLimitWeights() const;
  /// The scene as it stands, for undo.
  const SceneSnapshot& snapshot() const { return scene_; }
  /// The scene as a scenario to save: its start posture as initial_posture and its planned
  /// target (what live mode did is not part of it), and in rates mode the current x-dot as
  /// its velocity section.
  Scenario currentScenario() const;

  // ---- What the clock produced -------------------------------------------------------
  /// The live loop's options: K and the speed limit are the scene's (Scenario::live).
  const LiveStepOptions& liveOptions() const { return liveOptions_; }
  /// The last live step (its resolution holds q-dot, singular values and task errors), or in
  /// rates mode the resolution of x-dot at the shown posture.
  const LiveStepResult& lastStep() const { return lastStep_; }
  /// J_e, the additional tasks (J_c, z-dot^d, W_c) and the method's resolution of the instant
  /// on screen, the one source of the figures that describe it (the tasks a status line calls
  /// active, the matrices an inspector shows): live, the last step's; in rates mode, x-dot's
  /// at the posture; in trajectory mode, the cursor's planned x-dot resolved at its posture,
  /// also at t = T, where the run plans nothing (x-dot = 0) but the tasks still weigh q.
  const RateStep& shownRates() const;
  const CollisionReport& collisions() const { return collisions_; }
  const LiveTrace& trace() const { return trace_; }
  double liveTime() const { return liveTime_; }
  const std::optional<TrajectoryResult>& trajectory() const { return run_.trajectory(); }
  /// The planned run's figures (run_report.h), summed while it ran; empty without a run.
  const std::optional<RunReport>& runReport() const { return run_.report(); }
  /// Straight-line plan of the trajectory: start x_1 and the target it was planned to.
  const Eigen::VectorXd& plannedStart() const { return run_.start(); }
  const Eigen::VectorXd& plannedTarget() const { return run_.target(); }
  /// The planned run's path other than a line, as points to draw (the polyline's vertices, a
  /// circle at every degree); empty for a line, which plannedStart() and plannedTarget() give.
  const std::vector<Eigen::Vector2d>& plannedPath() const { return run_.outline(); }
  /// Where the scene's path starts, x_1 = f(q_1): the shown run's start, or without a run the
  /// start posture's end-effector position, where a run would start.
  Eigen::Vector2d pathStart() const;
  /// x_d(t) of the planned path at the cursor's time; nullopt for a line.
  std::optional<Eigen::Vector2d> desiredPositionAtCursor() const {
    return run_.desiredPositionAtCursor();
  }
  /// A polyline whose last point is this close to its start x_1 (m) is closed: its run's
  /// summary gives the drift |q(T) - q_1|, as a circle's gives one per cycle.
  static constexpr double kClosedPathGap = redlab::kClosedPathGap;
  /// A circle run: q at the end of each cycle (k = c N / K + 1), for ghost arms; else empty.
  const std::vector<Eigen::VectorXd>& cyclePostures() const { return run_.cyclePostures(); }
  int cursor() const { return run_.cursor(); }
  /// The status line as text (edits, the live loop's warnings); empty while it is the run's
  /// summary, which runSummary() gives.
  const std::string& status() const { return status_; }
  /// The status line while it is the summary of the run on screen (structured, for the front
  /// end to word); empty otherwise.
  const std::vector<RunMessage>& runSummary() const;
  bool statusIsError() const { return statusIsError_; }
  /// What the last edit changed beyond what it asked (N rounded up to a multiple of K, a circle
  /// shrunk into the reach), shown above the status line until the next edit or undo; empty
  /// when nothing.
  const std::string& statusNote() const { return statusNote_; }
  /// The status line's word that a run of `intervals` steps, above kMaxAutoReplanIntervals,
  /// waits for Plan: "N = 200000: press Plan (Ctrl+P) to plan".
  static std::string waitsForPlan(long long intervals);
  const FrameTiming& timing() const { return timing_; }
  /// Compare mode: the ghost arms of the scenario's variants (empty: compare mode is off).
  const std::vector<GhostArm>& ghosts() const { return compare_.ghosts(); }
  /// One row per arm, the scene's own first: live, running figures since the last restart
  /// (final error = the current distance to the target); trajectory, those of the runs.
  std::vector<ComparisonFigures> comparison() const;
  /// The walls moving obstacles bounce off in live mode (a square around the arm's reach).
  const ObstacleMotion& obstacleMotion() const { return *motion_; }
  bool anyObstacleMoving() const;

  // ---- Changing the scene ------------------------------------------------------------
  /// Validates and applies one edit; on failure the scene is untouched and the outcome says
  /// why. A trajectory on screen is re-run from the start posture after every edit but a plan
  /// change, keeping the cursor. A new scene (edit::LoadScene) without a velocity section
  /// opens with its run, planned and paused at t = 0, when its N is at most
  /// kMaxAutoReplanIntervals (above, it opens live and waits for Plan); with one, in rates
  /// mode. An arm edit in trajectory mode plans the new arm's run the same way.
  EditOutcome apply(const SceneEdit& edit);
  /// Brings back a snapshot (undo and redo); not an edit. Returns why not, or empty.
  std::string restore(const SceneSnapshot& snapshot);
  /// Says in the status line that a scene the front end could not even read (a file) was not
  /// loaded, as apply() says it of a scenario that cannot be used.
  void reportUnusableScene(const std::string& problem);
  /// The live loop's frame dt and the limits that are not part of the scene. K and the speed
  /// limit are the scene's (edit::SetLiveLoop, the scenario's live section): `options`' own
  /// are checked but not used. Returns why not, or empty.
  std::string setLiveOptions(const LiveStepOptions& options);

  // ---- Holding a joint ---------------------------------------------------------------
  /// Holds joint `joint` (0-based) still in the live step while a pose drag has its link in
  /// hand: only the drag moves it (edit::SetJointValue), and the other joints go on tracking
  /// the target around it (resolveRatesHolding()), the ghosts' too. Not an edit; a new scene
  /// lets go. Returns why not (no such joint), or empty.
  std::string holdJoint(int joint);
  /// Lets go of the held joint (the drag's release): the live step moves it again.
  void releaseJoint() { heldJoint_ = -1; }
  /// The joint held still (0-based), or -1.
  int heldJoint() const { return heldJoint_; }

  // ---- The clock ---------------------------------------------------------------------
  /// Switches mode; to trajectory mode without a run, plans one. Returns why not, or empty.
  std::string setMode(RunMode mode);
  /// Starts or stops the clock (the front end's timer follows running()).
  void setRunning(bool running);
  /// One frame of liveOptions().timeStep seconds.
  void step() { step(liveOptions_.timeStep); }
  /// One frame of dt seconds: a live step of every arm (obstacles moving), the trajectory
  /// cursor dt further (the clock stops at the end), or in rates mode a fresh resolution.
  /// A dt that is not a number > 0 does nothing.
  void step(double dt);
  /// Plans and runs Sec. 2.3 from the start posture to the scene's target with the scenario's
  /// T, N and alpha, at t = 0; switches to trajectory mode with the cursor at the start. A job the
  /// plan runner takes returns at once (empty) with planning() true; the run lands with
  /// acceptPlan().
  std::string planTrajectory();
  void setCursor(int sample);
  /// Moves the cursor by `delta` samples, clamped to the run.
  void stepCursor(int delta) { setCursor(cursor() + delta); }
  /// Back to the start: the cursor to 0 in trajectory mode (not an edit), else the scenario's
  /// initial posture and target (the edit ResetScene), with the traces emptied.
  EditOutcome reset();

  // ---- Planning off the caller's thread ------------------------------------------------
  /// Hands every plan of at least `handOverFromSteps` steps (PlanJob::totalSteps()) to
  /// `runner` instead of running it inside the call; smaller ones still run at once, with no
  /// hand-over to pay for. The runner must see to it that acceptPlan() is called later, on the
  /// session's thread, with runPlanJob()'s outcome (or that cancelPlanning() is). An empty
  /// runner (the default) runs every plan at once.
  void setPlanRunner(std::function<void(PlanJob)> runner, long long handOverFromSteps = 0);
  /// True while a handed-out job of the current scene is awaited.
  bool planning() const { return handOff_.awaiting(); }
  /// Steps of the awaited job (0 when none), what a progress bar counts to.
  long long planningSteps() const { return handOff_.steps(); }
  /// Copies what a run from the start posture to the scene's target needs, tagged with the
  /// generation. Changes nothing; planTrajectory() is the usual way to a run.
  PlanJob preparePlan(bool keepCursor) const;
  /// Installs a job's outcome as the run on screen (trajectory mode, the summary in the status
  /// line), or its failure in the status line, and returns why there is no run, or empty. An
  /// outcome of an older generation (the scene changed meanwhile) is dropped and only says so;
  /// a cancelled one installs nothing and leaves "Planning cancelled".
  std::string acceptPlan(PlanOutcome outcome);
  /// Stops waiting for the job handed out: its outcome will be dropped, nothing is installed,
  /// and the status says "Planning cancelled". Nothing while not planning.
  void cancelPlanning();

  /// The changes since the last call (SessionChange bits), and clears them.
  unsigned takeChanges() { return std::exchange(changes_, 0u); }

 private:
  void sceneReplaced();
  /// `replanAwaited`: a job was awaited when the edit came, and is to be planned again.
  void afterEdit(const EditEffects& effects, bool replanAwaited);
  /// A new scene, or a new arm in trajectory mode: plans its run when N is small enough to
  /// plan without a click (kMaxAutoReplanIntervals), else goes live and says to press Plan.
  /// Returns whether it planned.
  bool openWithRun();
  /// The status line's word that a run of this N waits for Plan.
  std::string waitsForPlan() const { return waitsForPlan(scenario().plan.intervals); }
  /// "Arm: 3 joints": the arm as it now is, after an arm edit and after an undo or redo.
  std::string armStatus() const;
  void setStatus(std::string message, bool error);
  void setStatusNote(std::string note);
  /// The status line becomes the summary of the run on screen.
  void showRunSummary();
  /// True when the status line already says `message` (as text, not the run's summary).
  bool statusSays(const std::string& message) const {
    return !statusDescribesRun_ && status_ == message;
  }
  /// Which joint is outside its range and whether anything brings it back; empty when none.
  std::string outsideRangeMessage() const;
  /// What holds a stuck arm short of its target ("link 2 held by O1; q1 at its upper
  /// limit"), from the last step's tasks.
  std::string stuckMessage() const;
  /// For the augmented method with the wrong number of task rows, how to fix it in the app.
  std::string augmentedRowsHint() const;
  /// The live loop's status after a frame: a failed step, a joint out of range, a stuck arm.
  void liveStatus(bool stuck);
  void refreshDerived();
  void resolveShownRates();
  /// Trajectory mode: shownRates() at the cursor.
  void resolveCursorRates();
  void liveFrame(double dt);
  void rebuildGhosts(bool keepPostures);
  void rebuildWalls();
  void clearTraces();
  void dropTrajectory();
  void emitFrame();
  void showSample(int sample);
  std::string runPlan(bool keepCursor);
  /// Makes any outcome in flight stale; a job awaited no longer is (its status goes).
  void invalidatePlanning();
  /// The live step's resolver settings: the scene's, with singular values for the readout.
  static ResolverSettings withDiagnostics(ResolverSettings settings);

  SceneSnapshot scene_;
  Eigen::VectorXd shownPosture_;
  FrameTiming timing_;
  unsigned changes_{0};
  bool running_{false};
  // The live run: its step, the collision check of the shown posture, the traces, the watch.
  LiveStepOptions liveOptions_;
  VelocityResolver resolver_;
  LiveStepResult lastStep_;
  CollisionChecker checker_;
  CollisionReport collisions_;
  LiveTrace trace_;
  std::unique_ptr<ObstacleMotion> motion_;
  double liveTime_{0.0};
  int heldJoint_{-1};
  StuckWatch stuck_;
  // The planned run and its playback, with the rates resolved at the cursor.
  PlannedRun run_;
  RateStep cursorRates_;
  Eigen::VectorXd cursorRate_;  ///< Workspace: the planned x-dot at the cursor.
  // Compare mode.
  CompareArms compare_;
  // The status line.
  std::string status_;
  std::string statusNote_;
  bool statusIsError_{false};
  bool statusDescribesRun_{false};       ///< The status is the summary of the run on screen.
  bool statusDescribesPlanning_{false};  ///< The status says a job is being planned.
  // Planning off the caller's thread.
  PlanHandOff handOff_;
};

}  // namespace redlab
