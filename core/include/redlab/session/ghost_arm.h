#pragma once
/// \file
/// Compare mode: one more method (a scenario variant) running beside the scene's own on the
/// same target and obstacles, drawn as a ghost arm.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "redlab/environment/collision_check.h"
#include "redlab/motion/comparison.h"
#include "redlab/motion/live_step.h"
#include "redlab/motion/trajectory.h"
#include "redlab/session/live_trace.h"

namespace redlab {

/// A variant's arm. Live, it has its own posture, step and running figures; in trajectory mode
/// its own run, with the posture at the session's cursor.
struct GhostArm {
  std::string label{};
  RedundancyProblem problem{};
  VelocityResolver resolver{};
  Eigen::VectorXd posture{};
  LiveStepResult step{};
  ComparisonFigures figures{};  ///< Running (live) or of its run (trajectory).
  CollisionReport collisions{};
  std::optional<TrajectoryResult> run{};
  /// Live trace on the session's clock. A frame whose step failed adds no sample, so the
  /// ghost's curves stop where its method failed.
  LiveTrace trace{};
};

}  // namespace redlab
