#pragma once
/// \file
/// What one graph of the plot panel shows (a quantity, its row, a unit factor and whose arm)
/// and its value at one sample of a live trace or of a planned run's history. Kept apart from
/// the panel so that the scene's arm and every compare-mode ghost read their curves the same way.

#include "document/scene_document.h"
#include "redlab/motion/trajectory.h"

namespace redlab::gui {

/// The quantity of one graph.
enum class PlotQuantity {
  JointPosition,
  JointRate,
  Position,
  AchievedVelocity,
  PlannedVelocity,   ///< Planned runs only.
  DistanceToTarget,  ///< Live trace only.
  PathDeviation,     ///< Planned runs only.
  VelocityError,     ///< Planned runs only: |x-dot - x-dot planned| over the position rows.
  JointDrift,        ///< Planned runs only: jointDrift(q_k, q_1), one norm over rad and m alike.
  Level,             ///< A constant (PlotSeries::level), as a horizontal line: a rate bound.
};

/// One graph: a quantity, its row (joint or task coordinate), a unit factor and the arm.
struct PlotSeries {
  PlotQuantity quantity{PlotQuantity::JointPosition};
  int row{0};
  double scale{1.0};  ///< 1000 for the errors, plotted in mm and mm/s.
  int ghost{-1};      ///< Index into SceneDocument::ghosts(), or -1 for the scene's own arm.
  double level{0.0};  ///< PlotQuantity::Level: the value at every sample.
};

/// The series' value in one live-trace sample; NaN for a quantity the trace does not hold or
/// a row it does not have.
double seriesValue(const PlotSeries& series, const TraceSample& sample);
/// The series' value at sample `k` of a planned run; NaN where the history has no such entry.
double seriesValue(const PlotSeries& series, const TrajectoryHistory& history, int k);

}  // namespace redlab::gui
