#pragma once
/// \file
/// The lab session's compare mode: the ghost arms of the scenario's variants beside the scene's
/// own, their live steps and running figures, their planned runs and their postures at the
/// playback cursor. A part of LabSession; empty (no ghosts) when compare mode is off.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/collision_check.h"
#include "redlab/motion/comparison.h"
#include "redlab/motion/live_step.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/ghost_arm.h"

namespace redlab {

/// The ghosts of compare mode and the figures of every arm, the scene's own first.
class CompareArms {
 public:
  /// One ghost per variant of the scenario, in the file's order.
  const std::vector<GhostArm>& ghosts() const { return ghosts_; }
  /// True when compare mode is off (the scenario has no variants).
  bool empty() const { return ghosts_.empty(); }
  /// One row per arm, the scene's first (labelled "scene: <method key>"); empty without ghosts.
  std::vector<ComparisonFigures> rows(const std::string& sceneMethodKey) const;

  /// One ghost per variant of `scenario`, each at `posture` (or, with `keepPostures`, where it
  /// was), its trace taken over from the ghost of the same label, with room for `traceSamples`.
  /// Without `keepPostures` every row starts again from the live posture toward `target`.
  void rebuild(const Scenario& scenario, const Eigen::VectorXd& posture,
               const Eigen::VectorXd& target, std::size_t traceSamples, bool keepPostures);
  /// A live frame: the scene's row takes its arm's step, then every ghost steps toward
  /// `target` with its own method (joint `heldJoint` held, -1: none) and is checked by Box2D.
  void liveFrame(const ArmModel& model, const std::vector<Obstacle>& obstacles,
                 const LiveStepOptions& options, const Eigen::VectorXd& target, int heldJoint,
                 double liveTime, const Eigen::VectorXd& sceneQ, const LiveStepResult& sceneStep,
                 const CollisionReport& sceneCollisions, double sceneMicros,
                 CollisionChecker& checker);
  /// Installs the rows and runs of a planned comparison (the scene's first); false when they
  /// do not fit the ghosts (one row and one run per arm).
  bool installRuns(const std::vector<ComparisonFigures>& rows,
                   std::vector<TrajectoryResult>& variantRuns);
  /// Every ghost at its run's posture at `cursor`, checked by Box2D.
  void showAtCursor(const ArmModel& model, const std::vector<Obstacle>& obstacles, int cursor,
                    CollisionChecker& checker);
  /// Empties every ghost's live trace (the clock starts again).
  void clearTraces();
  /// Leaving a planned run for the live sandbox: every arm starts again together from the
  /// live posture `posture` toward `target` (figures too), the runs kept for the way back.
  void restartLive(const ArmModel& model, const Eigen::VectorXd& posture,
                   const Eigen::VectorXd& target);
  /// Back to the planned run: the rows are the runs' figures again.
  void showRunFigures();

 private:
  /// A row's figures before its first live frame, for an arm at posture q.
  void startFigures(const ArmModel& model, const Eigen::VectorXd& target,
                    ComparisonFigures& figures, const Eigen::VectorXd& q);
  void accumulateFigures(const ArmModel& model, const Eigen::VectorXd& target,
                         ComparisonFigures& figures, const Eigen::VectorXd& q,
                         const LiveStepResult& step, const CollisionReport& collisions,
                         double micros);

  std::vector<GhostArm> ghosts_;
  ComparisonFigures sceneFigures_;
  std::vector<ComparisonFigures> runRows_;  ///< The installed runs' rows, the scene's first.
  Eigen::VectorXd x_;                       ///< Workspace of the figures.
  int liveFrames_{0};
};

}  // namespace redlab
