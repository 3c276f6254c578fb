#pragma once
/// \file
/// Plain data the lab session hands to its front ends: the run mode, the additional tasks the
/// panels switch, where a frame's time went, and the snapshot that brings a scene back.

#include <Eigen/Core>

#include "redlab/scenario/scenario.h"

namespace redlab {

/// What the session's clock does with the arm.
enum class RunMode {
  Live,        ///< Every frame, one live step toward the target (follows the mouse).
  Trajectory,  ///< A planned run of Sec. 2.3; frames advance the playback cursor.
  /// Velocity level (Examples 2.2-2.5): the arm stands still and the method resolves the
  /// desired end-effector rate x-dot at the current posture; q-dot is shown, not integrated.
  Rates,
};

/// The additional tasks a user switches on and off. Joint-limit avoidance is the
/// inequality-constraint task (Eq. 2.74-2.77) for every method but the null-space one, which
/// takes it as the p-norm cost (Eq. 2.88, projected by Eq. 2.94-2.97) instead.
enum class SessionTask { Orientation, JointLimits, Obstacles };

/// Where the last frame's time went (microseconds), for the status readout.
struct FrameTiming {
  double solverMicros{0.0};     ///< Live step: kinematics, tasks, method, integration.
  double collisionMicros{0.0};  ///< Box2D check of every link against every obstacle.
};

/// Everything an undo step or a saved file needs to bring a scene back: the scenario and the
/// per-scene state a user edits (the live sandbox's posture and target, x-dot of rates mode,
/// the mode). The start posture and the planned target are the scenario's.
struct SceneSnapshot {
  Scenario scenario{};
  Eigen::VectorXd posture{};
  Eigen::VectorXd target{};
  Eigen::VectorXd taskRate{};
  RunMode mode{RunMode::Live};
  /// Whether the compare list's arms run beside the scene's: a lesson step may hide them
  /// without dropping the list from the scenario, which Save writes.
  bool compareShown{true};
};

/// Two snapshots bring back the same scene: equal scenarios (sameScenario) and equal state.
bool sameSnapshot(const SceneSnapshot& a, const SceneSnapshot& b);

}  // namespace redlab
