#pragma once
/// \file
/// The one owner of the scene in the desktop app: the exercise (arm, method, tasks, obstacles,
/// plan), the current posture and target, the live loop's state and trace, the planned
/// trajectory and its cursor, the Box2D collision report and the status line.
///
/// Widgets never change the scene themselves: they call the request methods below (directly or
/// through signals wired by MainWindow) and redraw from the signals. Every request validates
/// its input and either applies it completely or leaves the scene untouched and returns a
/// message that names the field and the problem.

#include <QObject>
#include <QString>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "redlab/collision_check.h"
#include "redlab/comparison.h"
#include "redlab/live_step.h"
#include "redlab/obstacle_motion.h"
#include "redlab/scenario.h"
#include "redlab/trajectory.h"

namespace redlab::gui {

/// What the loop does with the arm.
enum class RunMode {
  Live,        ///< Every frame, one live step toward the target (follows the mouse).
  Trajectory,  ///< A planned run of Sec. 2.3; frames advance the timeline cursor.
  /// Velocity level (Examples 2.2-2.5): the arm stands still and the method resolves the
  /// desired end-effector rate x-dot at the current posture; q-dot is shown, not integrated.
  Rates,
};

/// One instant of the live trace, what the plots show in live mode.
struct TraceSample {
  double time{0.0};
  Eigen::VectorXd q{};
  Eigen::VectorXd jointRates{};
  Eigen::VectorXd x{};
  Eigen::VectorXd velocity{};  ///< Achieved x-dot = J_e q-dot
  double trackingError{0.0};   ///< |x^d - x| over the position components (m)
};

/// Where the last frame's time went (microseconds), for the status readout.
struct FrameTiming {
  double solverMicros{0.0};     ///< Live step: kinematics, tasks, method, integration.
  double collisionMicros{0.0};  ///< Box2D check of every link against every obstacle.
};

/// The additional tasks the panels switch on and off. Joint-limit avoidance is the
/// inequality-constraint task (Eq. 2.74-2.77) for configuration control and the p-norm cost
/// (Eq. 2.88, projected by Eq. 2.94-2.97) for the null-space method.
enum class SceneTask { Orientation, JointLimits, Obstacles };

/// Compare mode: one more method (a scenario variant) running beside the scene's own on the same
/// target, drawn as a ghost arm. Live, it has its own posture and running figures; in
/// trajectory mode its own run.
struct GhostArm {
  QString label;
  RedundancyProblem problem;
  VelocityResolver resolver;
  Eigen::VectorXd posture;
  LiveStepResult step;
  ComparisonFigures figures;  ///< Running (live) or of its run (trajectory).
  CollisionReport collisions;
  std::optional<TrajectoryResult> run;
  /// Live trace for the plots, like SceneDocument::trace() and on the same clock. A frame whose
  /// step failed adds no sample, so the ghost's curves stop where its method failed.
  std::deque<TraceSample> trace{};
};

/// Everything an undo step or a saved file needs to bring a scene back.
struct SceneSnapshot {
  Scenario scenario{};
  Eigen::VectorXd posture{};
  Eigen::VectorXd target{};
  Eigen::VectorXd taskRate{};
  RunMode mode{RunMode::Live};
};

class SceneDocument : public QObject {
  Q_OBJECT

 public:
  /// Seconds of live trace kept for the plots.
  static constexpr double kTraceSeconds = 10.0;
  /// Largest N the trajectory fields accept (a run of 10^5 steps takes about 0.1 s).
  static constexpr int kMaxIntervals = 100000;

  /// Thickness of the links as drawn and as Box2D checks them (m).
  static constexpr double kLinkThickness = 0.02;

  explicit SceneDocument(QObject* parent = nullptr);

  /// How Box2D models the bodies: 2 cm capsules against discs of radius r_o - 2 cm.
  static CollisionCheckOptions collisionOptions();

  /// The scene a first-time user sees: the PRR arm of Example 2.1 in live mode, configuration
  /// control with joint-limit and obstacle avoidance, a target and one obstacle.
  static Scenario defaultScenario();

  // ---- Reading -------------------------------------------------------------------------
  const Scenario& scenario() const { return scenario_; }
  const ArmModel& model() const { return scenario_.problem.model; }
  const ResolverSettings& settings() const { return scenario_.problem.settings; }
  const std::vector<Obstacle>& obstacles() const { return scenario_.obstacles; }
  /// The posture on screen: the live posture, or the trajectory's posture at the cursor.
  const Eigen::VectorXd& posture() const { return shownPosture_; }
  /// x^d (m entries of the task space).
  const Eigen::VectorXd& target() const { return target_; }
  /// The desired end-effector rate x-dot of rates mode (m entries).
  const Eigen::VectorXd& taskRate() const { return taskRate_; }
  /// End-effector position and orientation [x, y, phi] of the posture on screen.
  Eigen::Vector3d endEffector() const;
  RunMode mode() const { return mode_; }
  bool running() const { return timer_.isActive(); }
  bool taskEnabled(SceneTask task) const;
  /// Weight of a switched-on task: W_c of orientation/obstacles, W_0 of joint limits.
  double taskWeight(SceneTask task) const;
  CriticalPointRule criticalPointRule() const { return criticalPointRule_; }
  const LiveStepOptions& liveOptions() const { return liveOptions_; }
  /// The last live step (its resolution holds q-dot, singular values and task errors).
  const LiveStepResult& lastStep() const { return lastStep_; }
  const CollisionReport& collisions() const { return collisions_; }
  const std::deque<TraceSample>& trace() const { return trace_; }
  double liveTime() const { return liveTime_; }
  const std::optional<TrajectoryResult>& trajectory() const { return trajectory_; }
  /// Straight-line plan of the trajectory: start x_1 and the target it was planned to.
  const Eigen::VectorXd& plannedStart() const { return plannedStart_; }
  const Eigen::VectorXd& plannedTarget() const { return plannedTarget_; }
  int cursor() const { return cursor_; }
  const QString& statusMessage() const { return status_; }
  bool statusIsError() const { return statusIsError_; }
  const FrameTiming& timing() const { return timing_; }
  /// Compare mode: the ghost arms of the scenario's variants (empty: compare mode is off).
  const std::vector<GhostArm>& ghosts() const { return ghosts_; }
  /// One row per arm, the scene's own first: live, running figures since the last reset or
  /// edit (final error = the current distance to the target); trajectory, those of the runs.
  std::vector<ComparisonFigures> comparison() const;
  /// The walls moving obstacles bounce off in live mode (a square around the arm's reach).
  const ObstacleMotion& obstacleMotion() const { return *motion_; }
  bool anyObstacleMoving() const;
  /// Weight of Eq. 2.74 of each joint at the posture on screen (0 where it has no limits).
  Eigen::VectorXd jointLimitWeights() const;

  /// The scene as it stands, for undo.
  SceneSnapshot snapshot() const;
  /// The scene as a scenario to save: the current posture as initial_posture, the current
  /// target, and in rates mode the current x-dot as its velocity section.
  Scenario currentScenario() const;

  // ---- Requests: the scene -------------------------------------------------------------
  /// Brings back a snapshot (undo and redo). Returns a message if it no longer applies.
  QString restore(const SceneSnapshot& snapshot);
  /// Replaces the scene (a file or an example). The scene is untouched when it is not usable.
  QString loadScenario(const Scenario& scenario);
  /// Reads a scenario file (or a built-in one, ":/scenarios/..."); on failure the scene is
  /// untouched and the message says why.
  QString loadScenarioFile(const QString& path);
  /// Moves the target (position part; an orientation entry, if any, is kept).
  QString setTarget(const Eigen::Vector2d& position);
  QString setTargetOrientation(double phi);
  /// Rates mode: the desired end-effector velocity (position part; m/s).
  QString setTaskRate(const Eigen::Vector2d& velocity);
  /// Sets the posture (pose mode, or typed values). Clears the trajectory.
  QString setPosture(const Eigen::VectorXd& q);
  QString moveObstacle(int index, const Eigen::Vector2d& centre);
  QString setObstacleRadius(int index, double radius);
  QString setObstacleVelocity(int index, const Eigen::Vector2d& velocity);
  /// Adds an obstacle guarding every link; returns its index through `index` when given.
  QString addObstacle(const Eigen::Vector2d& centre, double radius, int* index = nullptr);
  QString removeObstacle(int index);
  /// Sets (or with std::nullopt removes) the limits of one joint.
  QString setJointLimits(int joint, const std::optional<JointLimits>& limits);

  // ---- Requests: the method ------------------------------------------------------------
  QString setMethod(Method method);
  /// Replaces every method parameter at once (lambda, weights, tolerances).
  QString setSettings(const ResolverSettings& settings);
  QString setTaskEnabled(SceneTask task, bool enabled);
  QString setTaskWeight(SceneTask task, double weight);
  QString setCriticalPointRule(CriticalPointRule rule);
  /// k_r of the obstacle task (obstacle_task.h): 0 is the book's task, which only stops the
  /// approach; the app's default 2/s also pushes a link back out of a surface of influence.
  QString setRecoveryGain(double gain);
  double recoveryGain() const { return recoveryGain_; }
  /// The p of the p-norm joint-range cost (Eq. 2.88) and the step gain k of v = -k grad Phi.
  QString setCostParameters(double p, double stepGain);
  QString setLiveOptions(const LiveStepOptions& options);
  /// Compare mode: adds the scene's current method and parameters as a variant (at most 4).
  QString addVariant(const QString& label);
  QString removeVariant(int index);

  // ---- Running -------------------------------------------------------------------------
  QString setMode(RunMode mode);
  /// Starts or stops the fixed-timestep timer that calls step().
  void setRunning(bool running);
  /// One frame: a live step, or the trajectory cursor one sample forward. Tests call it directly.
  void step();
  /// Plans and runs Sec. 2.3 from the current live posture to the target with the scenario's
  /// T, N and alpha; switches to trajectory mode with the cursor at the start. While a
  /// trajectory is shown, every scene edit (a dragged target or obstacle, a new parameter)
  /// re-runs it at once from the same start, keeping the cursor.
  QString planTrajectory();
  QString setPlan(double period, int intervals, double deceleration, Integrator integrator);
  void setCursor(int sample);
  /// Moves the cursor by `delta` samples (step forward or back), clamped to the run.
  void stepCursor(int delta);
  /// Back to the start: the cursor to 0 in trajectory mode, the scenario's initial posture live.
  void reset();

 signals:
  /// The structure changed: arm, limits, obstacles, tasks, method or parameters.
  void sceneChanged();
  /// A request changed the scene (target, posture, obstacle, limit, method, parameter, load).
  /// Not emitted by step() or restore(): an undo stack records an entry on this signal.
  void edited();
  /// The posture, target, collision report or live trace changed (every frame while running).
  void frameChanged();
  /// A new trajectory was planned or the old one was dropped.
  void trajectoryChanged();
  /// Variants were added, removed or rebuilt.
  void comparisonChanged();
  void cursorChanged(int sample);
  void modeChanged(RunMode mode);
  void runningChanged(bool running);
  void statusChanged();

 private:
  QString applyScenario(Scenario candidate);
  void setStatus(const QString& message, bool error);
  void refreshDerived();
  void recordTrace();
  /// Empties the live trace of the scene's arm and of every ghost.
  void clearTraces();
  void dropTrajectory();
  void liveFrame();
  /// Rates mode: resolves x-dot at the shown posture into lastStep_.
  void resolveShownRates();
  void emitFrame();
  /// Rebuilds the ghosts from scenario_.variants (problems, postures, figures).
  void rebuildGhosts(bool keepPostures);
  /// After a variant was added or removed: restart the ghosts, report the edit, re-run.
  void variantsEdited();
  void stepGhosts();
  void showGhostsAtCursor();
  void accumulateFigures(ComparisonFigures& figures, const Eigen::VectorXd& q,
                         const LiveStepResult& step, const CollisionReport& collisions,
                         double micros);
  /// Shows trajectory sample k without moving the playback clock.
  void showSample(int sample);
  /// Applies `apply` to obstacle `index` unless the index is bad or `problem` is not empty.
  QString editObstacle(int index, const QString& problem,
                       const std::function<void(Obstacle&)>& apply);
  /// Rebuilds the candidate's tasks and cost; if they are valid, makes it the scene and reports
  /// the edit, else returns why and leaves the scene as it was.
  QString commitScenario(Scenario candidate);
  /// Applies `apply` to the scenario's task of that kind, if it is on, and rebuilds.
  QString editObstacleTask(SceneTask task, const std::function<void(ScenarioTask&)>& apply);
  /// Re-runs the shown trajectory after an edit; returns false when it could not be run.
  QString runPlan(bool keepCursor);
  void sceneEdited();

  Scenario scenario_;
  Eigen::VectorXd livePosture_;
  Eigen::VectorXd shownPosture_;
  Eigen::VectorXd target_;
  Eigen::VectorXd taskRate_;
  RunMode mode_{RunMode::Live};
  CriticalPointRule criticalPointRule_{CriticalPointRule::ClampToLink};
  LiveStepOptions liveOptions_;
  VelocityResolver resolver_;
  LiveStepResult lastStep_;
  CollisionChecker checker_;
  CollisionReport collisions_;
  std::deque<TraceSample> trace_;
  std::vector<GhostArm> ghosts_;
  std::unique_ptr<ObstacleMotion> motion_;
  ComparisonFigures mainFigures_;
  int liveFrames_{0};
  int editBatch_{0};  ///< > 0 while one request makes several edits; edited() is sent once.
  double liveTime_{0.0};
  std::optional<TrajectoryResult> trajectory_;
  Eigen::VectorXd plannedStart_;
  Eigen::VectorXd plannedTarget_;
  int cursor_{0};
  double playbackTime_{0.0};
  // The null-space method's joint-limit cost: derived from the limits by the app (and then
  // following them) or read from a file (and then kept as written).
  bool costFollowsLimits_{false};
  double costP_{6.0};
  double costStepGain_{1.0};
  double recoveryGain_{2.0};
  QString status_;
  bool statusIsError_{false};
  FrameTiming timing_;
  QTimer timer_;
};

}  // namespace redlab::gui
