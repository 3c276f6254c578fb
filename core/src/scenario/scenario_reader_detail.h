#pragma once
/// \file
/// The pieces of parseScenario() (scenario_reader.cpp), one file per section of the format
/// (docs/scenario-format.md): scenario_read_arm.cpp (the arm and what it can reach),
/// scenario_read_path.cpp (path and trajectory), scenario_read_method.cpp (the method, as the
/// catalogue describes it), scenario_read_tasks.cpp (tasks, cost and obstacles) and
/// scenario_read_checks.cpp (the checks across sections) and scenario_read_lesson.cpp (the
/// lesson, format version 2) and scenario_read_live.cpp (the live loop's section, version 2).
/// Internal to the core.

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "redlab/scenario/scenario.h"
#include "scenario/scenario_json.h"
#include "scenario/scenario_names.h"

namespace redlab::scenario_detail {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Bounds that keep a mistyped or hostile file from asking for absurd work; none is near what a
// planar exercise needs.
constexpr std::size_t kMaxJoints = kMaxArmJoints;
constexpr long long kMaxIntervals = kMaxPlanIntervals;
constexpr std::size_t kMaxObstacles = 64;
constexpr std::size_t kMaxTasks = 16;
// A drawn path is simplified to at most 64 points; a file may give more, within reason.
constexpr std::size_t kMaxPathPoints = 1024;
// More cycles than this would make each cycle a handful of steps even at the largest N.
constexpr long long kMaxPathCycles = 10'000;

/// Collects the warnings of one file as "field: text".
class WarningList {
 public:
  explicit WarningList(std::vector<std::string>& out) : out_(out) {}
  /// Adds "field: text".
  void add(const std::string& field, const std::string& text) {
    out_.push_back(field + ": " + text);
  }

 private:
  std::vector<std::string>& out_;
};

/// The value `field` names in `table`; fails naming the known keys.
template <typename Value>
Value readChoice(const Field& field, const NameTable<Value>& table, const std::string& what) {
  const std::string key = field.string();
  if (const auto value = scenario_detail::valueOf(table, key))
    return *value;
  field.fail("unknown " + what + " \"" + printableKey(key) + "\"; expected " +
             scenario_detail::keyList(table));
}

/// Fails at `field` (a section, `what`: "a lesson") when the file's `version` is older than
/// the `needed` one that added the section.
inline void requireVersion(const Field& field, const std::string& what, int needed, int version) {
  if (version < needed)
    field.fail(what + " needs \"version\": " + std::to_string(needed) + " (this file says " +
               std::to_string(version) + ")");
}

/// The number in `key`, or `fallback` when it is absent.
inline double optionalNumber(const Field& object, const char* key, double fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->number() : fallback;
}

/// The number >= `lower` in `key`, or `fallback` when it is absent.
inline double optionalNumberAtLeast(const Field& object, const char* key, double lower,
                                    double fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->numberAtLeast(lower) : fallback;
}

/// The number > `lower` in `key`, or `fallback` when it is absent.
inline double optionalNumberAbove(const Field& object, const char* key, double lower,
                                  double fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->numberAbove(lower) : fallback;
}

/// The string in `key`, or `fallback` when it is absent.
inline std::string optionalString(const Field& object, const char* key,
                                  const std::string& fallback) {
  const auto member = object.optionalMember(key);
  return member ? member->string() : fallback;
}

// -- the arm (scenario_read_arm.cpp) ------------------------------------------------------

/// The "arm" member: a preset's name or an object with "joints".
ArmModel readArm(const Field& field, WarningList& warnings);
/// Why `point` is out of the arm's reach (empty: it is within reach).
std::string reachProblem(const ArmModel& arm, const Eigen::Vector2d& point);
/// Fails at `targetField` when `target` (x, y first) is out of the arm's reach.
void checkReachable(const Field& targetField, const ArmModel& arm, const Eigen::VectorXd& target);
/// The points of a circle nearest to and farthest from the base, which must both be in reach.
std::pair<Eigen::Vector2d, Eigen::Vector2d> circleExtremes(const Eigen::Vector2d& centre,
                                                           double radius);

// -- path and trajectory (scenario_read_path.cpp) -----------------------------------------

/// The shape of the path; what depends on the start x_1 is checked by checkPathStart().
TrajectoryPath readPath(const Field& field, const ArmModel& arm);
/// The checks of a path that need x_1 = f(q_1), N and the integrator (its K_p dt must be
/// stable, path_gain_stability.h); sets the plan's target to its end.
void checkPathStart(const Field& root, Scenario& scenario);
/// The "trajectory" member into `plan`, whose path is already read.
void readTrajectory(const Field& field, TrajectoryPlan& plan, WarningList& warnings);

// -- the method (scenario_read_method.cpp) ------------------------------------------------

/// A "method" object, its members as the method catalogue names them, for n joints and m task
/// coordinates.
ResolverSettings readMethod(const Field& field, int n, int m);

// -- tasks, cost and obstacles (scenario_read_tasks.cpp) ----------------------------------

/// One entry of "tasks".
ScenarioTask readTask(const Field& field, int n);
/// A "cost" object.
ScenarioCost readCost(const Field& field, int n);
/// One entry of "obstacles".
Obstacle readObstacle(const Field& field, int n);

// -- across sections (scenario_read_checks.cpp) -------------------------------------------

/// The checks that need several sections, before the problem's tasks are built.
void crossCheck(const Field& root, const Scenario& scenario, int n, int m, WarningList& warnings);
/// Why the scene's tasks do not fit the augmented method when `settings` is that method (it
/// needs n - m task rows, Eq. 2.36); empty when they fit or the method is another. Needs the
/// problem's tasks built (rebuildScenarioProblem()).
std::string augmentedRowsProblem(const Scenario& scenario, const ResolverSettings& settings, int n,
                                 int m);
/// The checks of the tasks against the method, once rebuildScenarioProblem() has built them.
void checkTasksAgainstMethod(const Field& root, const Scenario& scenario, int n, int m,
                             WarningList& warnings);

// -- the lesson (scenario_read_lesson.cpp) ------------------------------------------------

/// The "lesson" member, checked against the scene read so far (its problem built and its
/// tasks checked): T, the compare list, the joints, obstacles and the method's matrices. What
/// only disagrees with the scene is left out of the step with a warning; the rest refuses.
Lesson readLesson(const Field& field, const Scenario& scenario, int n, int m,
                  WarningList& warnings);

// -- the live loop (scenario_read_live.cpp) -----------------------------------------------

/// The "live" member: K and the speed limit of the live loop, each > 0 (checkLiveStepOptions()).
ScenarioLive readLive(const Field& field);

}  // namespace redlab::scenario_detail
