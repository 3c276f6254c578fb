#pragma once
/// \file
/// Scenario files: one JSON document describes a whole planar redundant-arm exercise (the arm,
/// the method of step 4, its additional tasks and cost, obstacles and the trajectory plan of
/// Sec. 2.3). The format is documented field by field in docs/scenario-format.md.
///
/// The JSON parser stays inside the core; this header only speaks in core types.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/task_description.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/live_step.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/lesson.h"

namespace redlab {

/// The newest format version this build reads (it reads every one from 1 on).
inline constexpr int kScenarioFormatVersion = 2;
/// The version that added the "lesson" section. toJson() writes it for a scenario with a
/// lesson and version 1 otherwise, so a file without one reads in older builds too.
inline constexpr int kLessonFormatVersion = 2;
/// The version that added the "live" section; toJson() writes it only for a scenario whose
/// live section differs from the defaults, by the same rule as the lesson's.
inline constexpr int kLiveFormatVersion = 2;

/// Limits of the plan and the cost that the file format, the lab session's edits and the
/// app's fields share, so that what one accepts the others accept too.
/// The shortest T (s): dt = T / N divides the distance to go (Eq. 2.69).
inline constexpr double kMinPlanPeriod = 1e-6;
/// The largest N a file, the CLI's --steps and the app's N field accept. A run of 10^7 steps
/// takes about a minute and 1.3 GB (Example 2.6 on a 2-core machine): the app re-plans by
/// itself only up to kMaxAutoReplanIntervals and waits for Plan beyond.
inline constexpr int kMaxPlanIntervals = 10'000'000;
/// Largest number of joints an arm may have (the file format and the arm editor).
inline constexpr int kMaxArmJoints = 32;
/// The largest N the app re-plans at after an edit without a click (about 0.1 s, 14 MB).
inline constexpr int kMaxAutoReplanIntervals = 100'000;
/// The largest p of the p-norm cost (Eq. 2.88): |y|^p overflows long before p = 1000, and
/// p = 6 already approximates the infinity norm.
inline constexpr double kMaxCostNormOrder = 100.0;

/// A scenario file that cannot be used. what() reads like a compiler diagnostic:
/// "<source>:<line>:<column>: <field>: <problem>", with the line and column only where the
/// parser knows them (syntax errors) and the field path (e.g. `arm.joints[2].limits.lower`,
/// indices 0-based as in the JSON) only where one field is at fault.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string source, std::string field, std::string problem, int line = 0,
                int column = 0);

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }
  int line() const { return line_; }  ///< 1-based; 0 when unknown.
  int column() const { return column_; }

 private:
  std::string source_;
  std::string field_;
  std::string problem_;
  int line_;
  int column_;
};

/// One entry of the file's "tasks" list as plain data. The AdditionalTask objects in
/// RedundancyProblem::tasks do not expose their parameters, so the scenario keeps these to
/// write the file back (toJson) and to rebuild the problem after an edit. The members are the
/// parameters of the task catalogue (task_description.h), which gives their file fields,
/// bounds and defaults; taskNumber() and taskList() reach them by TaskField.
struct ScenarioTask {
  using Type = TaskType;
  Type type{Type::Orientation};
  double rate{0.0};           ///< Orientation: desired rate of phi (rad/s).
  double weight{1.0};         ///< Orientation and obstacles: the row weight W_c.
  Eigen::VectorXd rates{};    ///< Joint positions: z-dot^d (one per row; empty: zeros).
  Eigen::VectorXd weights{};  ///< Joint positions: diag(W_c) (one per row; empty: ones).
  /// Joint positions: the held joints, 0-based here and 1-based in the file; empty: all n.
  std::vector<int> joints{};
  double w0{50.0};  ///< Joint limits: W_0 of Eq. 2.74.
  CriticalPointRule criticalPoint{CriticalPointRule::ClampToLink};  ///< Obstacles.
  /// Obstacles: k_r (1/s) that pushes a link back out; joint limits: k_q (1/s) that brings a
  /// joint back inside its range. 0: the book's task.
  double recoveryGain{0.0};
};

/// The number kept in `field` (TaskField::Rate, Weight, W0 or RecoveryGain). Throws
/// std::invalid_argument for the other fields.
double& taskNumber(ScenarioTask& task, TaskField field);
/// As above, read-only.
double taskNumber(const ScenarioTask& task, TaskField field);
/// The list kept in `field` (TaskField::Rates or Weights). Throws std::invalid_argument for
/// the other fields.
Eigen::VectorXd& taskList(ScenarioTask& task, TaskField field);
/// As above, read-only.
const Eigen::VectorXd& taskList(const ScenarioTask& task, TaskField field);

/// A task of `type` with every parameter at its catalogue default, as a file entry that gives
/// only its "type" reads.
ScenarioTask defaultTask(TaskType type);

/// The file's "cost" object: a joint-range cost for the null-space method (Eq. 2.85-2.89).
struct ScenarioCost {
  enum class Type { Quadratic, PNorm };
  Type type{Type::PNorm};
  double p{6.0};             ///< Only for PNorm.
  Eigen::VectorXd centre{};  ///< q_c (n)
  Eigen::VectorXd range{};   ///< Delta q (n, every entry > 0)
  Eigen::VectorXd gain{};    ///< diag(K) (n; empty: ones)
  double stepGain{1.0};      ///< k of v = -k grad Phi (RedundancyProblem::costGain)
};

/// The file's "velocity" object: a velocity-level exercise (Examples 2.2-2.5). At the initial
/// posture, resolve J_e q-dot = x-dot with the scenario's method and tasks; the desktop app shows
/// q-dot as arrows and the matrices, and lets the student drag x-dot.
struct VelocityExercise {
  Eigen::VectorXd taskRate{};   ///< x-dot (m entries of the task space)
  Eigen::VectorXd secondary{};  ///< v of the null-space method (n; empty: zero)
};

/// One entry of the file's "compare" list: another method (or the same one with other
/// parameters) to run beside the scenario's own, on the same arm, plan and obstacles. Tasks and
/// cost default to the scenario's; a variant may replace them (an empty list: no tasks).
struct ScenarioVariant {
  std::string label{};
  ResolverSettings settings{};
  std::optional<std::vector<ScenarioTask>> tasks{};
  /// Replaces the scenario's cost when `replacesCost`; std::nullopt then means no cost.
  std::optional<ScenarioCost> cost{};
  bool replacesCost{false};
};

/// The file's "live" section (format version 2): the live loop's gain K of
/// x-dot = K (x^d - x) and its largest end-effector speed (live_step.h), which the Solver panel
/// sets. They belong to the scene, since a scene tuned to be watched live is only watched the
/// same way with them. The defaults are LiveStepOptions' own.
struct ScenarioLive {
  double gain{LiveStepOptions{}.gain};          ///< K (1/s), > 0
  double maxSpeed{LiveStepOptions{}.maxSpeed};  ///< Largest |x-dot| of the position (m/s), > 0
  /// Whether both are the defaults: toJson() then writes no section.
  bool isDefault() const {
    const ScenarioLive defaults;
    return gain == defaults.gain && maxSpeed == defaults.maxSpeed;
  }
};

/// `base` (the frame's dt and the limits a scene does not hold) with the section's K and speed.
LiveStepOptions liveStepOptions(const ScenarioLive& live, LiveStepOptions base = {});

/// A loaded exercise. `problem`, `plan` and `obstacles` (its environment) are ready for
/// runTrajectory(). `problem.tasks` and `problem.cost` are built from
/// `tasks` and `cost`; after editing those, call rebuildScenarioProblem(). The obstacles are
/// read by the tasks at each evaluation, so moving one needs no rebuild.
struct Scenario {
  std::string name{};         ///< Short identifier, also the file's stem (example-2.6).
  std::string title{};        ///< One line for menus.
  std::string description{};  ///< What to watch for, for the example browser.
  RedundancyProblem problem{};
  TrajectoryPlan plan{};
  std::vector<Obstacle> obstacles{};  ///< Links 0-based here, 1-based in the file.
  std::vector<ScenarioTask> tasks{};
  std::optional<ScenarioCost> cost{};
  std::optional<VelocityExercise> velocity{};
  std::vector<ScenarioVariant> variants{};  ///< The "compare" list (compare mode).
  /// The "lesson" section (format version 2): the steps that walk a class through the scene.
  std::optional<Lesson> lesson{};
  /// The "live" section (format version 2): how the live loop follows the target.
  ScenarioLive live{};
  /// Things that were accepted but deserve a look (a negative buffer taken as its magnitude,
  /// a cost the method ignores, ...). Each names the field.
  std::vector<std::string> warnings{};
  std::string source{};  ///< Where it was read from (not written by toJson()).
};

/// Parses and validates a scenario document. `sourceName` (a file name or a label such as
/// "<editor>") heads every error message. Throws ScenarioError.
Scenario parseScenario(const std::string& text, const std::string& sourceName);

/// What keeps `path`, run from the posture `posture`, from being this scenario's path: what
/// the reader would say of it in a file (the field, e.g. `path.points[3]`, and the problem), or
/// nullopt for a path a saved scene reads back. A line is always fine. The app checks a drawn
/// or dragged path with it, so that the scene it saves loads again.
std::optional<PathIssue> findScenarioPathIssue(const Scenario& scenario, const TrajectoryPath& path,
                                               const Eigen::VectorXd& posture);

/// Why `path` names something that exists but cannot be read as a scenario file: "is a
/// directory, ...", "is not a regular file (a FIFO); give a scenario .json file" (or a device,
/// a socket), "is a loop of symbolic links (too many levels ...)" for links that lead back to
/// themselves; nothing for a regular file or a path where nothing is. Uses stat alone: a FIFO
/// or a device is never opened, so asking never blocks. The CLI and the app word these cases
/// with it.
std::optional<std::string> fileKindProblem(const std::string& path);

/// Reads and parses a file. Throws ScenarioError (also when the file cannot be read, with
/// fileKindProblem()'s words for what is not a regular file; a FIFO is never opened).
Scenario loadScenarioFile(const std::string& path);

/// Writes the scenario as a version-1 document, or version 2 when it has a lesson or a live
/// section other than the defaults (2-space indented, fields in the documented order). For
/// every scenario parseScenario() accepts, parseScenario(toJson(s)) reproduces s (warnings
/// aside: a negative buffer is written as the magnitude that was used).
std::string toJson(const Scenario& scenario);

/// Whether two scenarios describe the same exercise: every field the file format holds is
/// equal (compared as toJson() writes them, so a field added to the format is compared too).
/// Warnings and the source path do not count.
bool sameScenario(const Scenario& a, const Scenario& b);

/// Rebuilds scenario.problem.tasks and scenario.problem.cost from scenario.tasks and .cost (as
/// parseScenario() does). Throws std::invalid_argument for parameters the task or cost classes
/// reject, and for obstacles that are not finite (checkObstacles).
void rebuildScenarioProblem(Scenario& scenario);

/// The scenario's own run: runTrajectory(problem, plan, obstacles).
TrajectoryResult runTrajectory(const Scenario& scenario);

/// The problem a variant runs: the scenario's arm and task space with the variant's method,
/// and its tasks and cost where it gives them. Throws std::invalid_argument as
/// rebuildScenarioProblem() does.
RedundancyProblem variantProblem(const Scenario& scenario, const ScenarioVariant& variant);

/// One velocity-level step of the scene at its initial posture (a velocity exercise, Examples
/// 2.2-2.5): x-dot.
struct InitialRates {
  Eigen::VectorXd taskRate{};  ///< x-dot: the velocity section's, zeros without one.
  RateStep step{};             ///< J_e, the tasks, v (step.secondary) and the resolution.
};

/// Resolves J_e q-dot = x-dot at the initial posture with `settings` (keepMatrices as given)
/// and the scene's tasks among its obstacles; v is the velocity section's "secondary" where it
/// gives one, else the cost's step (Eq. 2.21). Throws std::invalid_argument as
/// VelocityResolver does (settings no method accepts, the augmented method without n - m rows).
InitialRates resolveInitialRates(const Scenario& scenario, const ResolverSettings& settings);

/// Directories searched for scenarios by name, in order: share/redundancy-lab/scenarios beside
/// the running executable's bin/ (an installed copy, wherever its prefix was moved), then the
/// colon-separated directories of the environment variable REDLAB_SCENARIOS if it is set, else
/// the source tree's resources/scenarios when the executable lies inside the build tree.
std::vector<std::string> scenarioSearchPaths();

/// Every *.json file in the search directories, sorted by name within each directory; a name
/// found in an earlier directory hides the same name in later ones.
std::vector<std::string> listScenarioFiles();

/// Resolves "example-2.6" (or "example-2.6.json") to a file in the search directories; a path
/// to an existing file is returned unchanged. Throws ScenarioError listing where it looked.
std::string findScenario(const std::string& nameOrPath);

}  // namespace redlab
