#pragma once
/// \file
/// The live arm's progress watch, a part of LabSession: the arm counts as stuck once its tip has
/// stood (moved less than a millimetre) for a second while it is more than a millimetre short
/// of its target, and the status line says so when it comes to rest and once a second after.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/motion/live_step.h"

namespace redlab {

/// An obstacle whose avoidance row holds a link of a stuck arm (both 0-based).
struct ObstacleHold {
  int link{0};
  int obstacle{0};
};

/// The holds as the stuck message words them, each pair once: links in a row held by the same
/// obstacles share a range ("links 30–32 held by O1 and O2"), more than three obstacles are
/// counted with the first three named ("held by 14 obstacles: O1, O2, O3, …"), and past three
/// such groups the rest is counted ("12 more links held"). Empty for no holds.
std::string describeObstacleHolds(std::vector<ObstacleHold> holds);

/// Whether the live arm stands short of its target, and when to say so again.
class StuckWatch {
 public:
  /// Watches the step just taken at `liveTime` (s); true while the arm is stuck.
  bool update(const LiveStepResult& step, double liveTime);
  /// True when a stuck arm is due to be reported again at `liveTime` (once a second); marks it
  /// reported.
  bool reportDue(double liveTime);
  /// Starts watching again (the clock restarted).
  void restart();

 private:
  Eigen::Vector2d anchor_{Eigen::Vector2d::Zero()};  ///< Where the tip was when it last moved.
  double since_{-1.0};                               ///< Since when; -1: not watching yet.
  bool stuck_{false};
  double reported_{0.0};  ///< The live time the stuck arm was last reported at.
};

}  // namespace redlab
