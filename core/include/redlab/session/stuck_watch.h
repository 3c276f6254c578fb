#pragma once
/// \file
/// The live arm's progress watch, a part of LabSession: the arm counts as stuck once its tip has
/// stood (moved less than a millimetre) for a second while it is more than a millimetre short
/// of its target, and the status line says so when it comes to rest and once a second after.

#include <Eigen/Core>

#include "redlab/motion/live_step.h"

namespace redlab {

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
