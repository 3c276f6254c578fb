#pragma once
/// \file
/// The desktop app's own choices, kept in the core so that the session and its tests share
/// them: the scene a first-time user sees, the recovery gain a task gets when switched on, and
/// how Box2D models the bodies (a task's weights start at the task catalogue's defaults,
/// task_description.h).

#include <cstddef>

#include "redlab/environment/collision_check.h"
#include "redlab/scenario/scenario.h"

namespace redlab {

/// k_r of the app's obstacle task: it pushes a link that is inside a surface of influence back
/// out; the book's task (k_r = 0) would leave a link where a drag dropped it.
inline constexpr double kLabRecoveryGain = 2.0;
/// The p-norm cost's p and step gain when the app derives it from the limits: p = 6 pushes
/// harder near the limits than the quadratic p = 2 of Example 2.8 (Eq. 2.88).
inline constexpr double kDefaultCostP = 6.0;
inline constexpr double kDefaultCostStepGain = 1.0;
/// Thickness of the links as drawn and as Box2D checks them (m): the one the obstacles'
/// default body radius leaves out of r_o.
inline constexpr double kLabLinkThickness = kDefaultLinkThickness;
/// Largest N a plan may have in the app: the scenario format's (scenario.h).
inline constexpr int kMaxLabIntervals = kMaxPlanIntervals;
/// Compare mode: at most this many variants beside the scene's own method.
inline constexpr std::size_t kMaxVariants = 4;
/// The app's shortcut for Run > Plan trajectory, in QKeySequence's portable text: the menu
/// binds it and the status line names it (LabSession::waitsForPlan()).
inline constexpr const char* kPlanShortcut = "Ctrl+P";
/// Seconds of live trace kept for the plots.
inline constexpr double kTraceSeconds = 10.0;

/// The scene a first-time user sees: the PRR arm of Example 2.1 in live mode, configuration
/// control with joint-limit and obstacle avoidance, at rest on its target, one obstacle.
Scenario defaultLabScenario();

/// 2 cm capsules against each obstacle's body (Obstacle::effectiveBodyRadius(), by default
/// r_o - 2 cm: the book adds the link thickness to the radius, Sec. 2.4.2), so the avoidance
/// task holds a guarded link about 1 cm off the body. The same as CollisionCheckOptions{},
/// which the CLI and compareVariants() use.
CollisionCheckOptions labCollisionOptions();

/// The p-norm joint-range cost of Eq. 2.88 built from the arm's limits: centre and range of
/// every joint with both limits; joints without them get a range so wide that their gradient
/// is negligible.
ScenarioCost costFromLimits(const ArmModel& model, double p, double stepGain);

/// Whether `cost` is the p-norm cost costFromLimits() derives from the model's limits (with
/// the cost's own p and step gain). A cost the app derived follows the limits when they change;
/// one read from a file keeps its numbers. Which one it is shows in the numbers themselves, so
/// nothing has to remember it.
bool costFollowsLimits(const ScenarioCost& cost, const ArmModel& model);

}  // namespace redlab
