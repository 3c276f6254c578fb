#include "plots/plot_series.h"

#include <cmath>
#include <limits>

#include "redlab/motion/run_report.h"

namespace redlab::gui {
namespace {

/// "No value here": QCustomPlot leaves a gap at a NaN sample.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double entry(const Eigen::VectorXd& v, int row) {
  return row < v.size() ? v[row] : kNaN;
}

double entry(const TrajectoryHistory::ConstRows& m, int row, int column) {
  return row < m.rows() && column < m.cols() ? m(row, column) : kNaN;
}

}  // namespace

double seriesValue(const PlotSeries& series, const TraceSample& sample) {
  switch (series.quantity) {
    case PlotQuantity::JointPosition:
      return series.scale * entry(sample.q, series.row);
    case PlotQuantity::JointRate:
      return series.scale * entry(sample.jointRates, series.row);
    case PlotQuantity::Position:
      return series.scale * entry(sample.x, series.row);
    case PlotQuantity::AchievedVelocity:
      return series.scale * entry(sample.velocity, series.row);
    case PlotQuantity::DistanceToTarget:
      return series.scale * sample.trackingError;
    case PlotQuantity::Level:
      return series.level;
    default:
      return kNaN;  // A quantity of planned runs only.
  }
}

double seriesValue(const PlotSeries& series, const TrajectoryHistory& history, int k) {
  switch (series.quantity) {
    case PlotQuantity::JointPosition:
      return series.scale * entry(history.q(), series.row, k);
    case PlotQuantity::JointRate:
      return series.scale * entry(history.jointRates(), series.row, k);
    case PlotQuantity::Position:
      return series.scale * entry(history.x(), series.row, k);
    case PlotQuantity::AchievedVelocity:
      return series.scale * entry(history.achievedVelocity(), series.row, k);
    case PlotQuantity::PlannedVelocity:
      return series.scale * entry(history.plannedVelocity(), series.row, k);
    case PlotQuantity::PathDeviation:
      return series.scale * entry(history.pathDeviation(), 0, k);
    case PlotQuantity::VelocityError: {
      // Over the position rows only, so that the value is a speed in one unit.
      const double dx =
          entry(history.achievedVelocity(), 0, k) - entry(history.plannedVelocity(), 0, k);
      const double dy =
          entry(history.achievedVelocity(), 1, k) - entry(history.plannedVelocity(), 1, k);
      return series.scale * std::hypot(dx, dy);
    }
    case PlotQuantity::JointDrift: {
      const auto q = history.q();
      if (k >= q.cols())
        return kNaN;
      // The same drift as the run's report (run_report.h): one norm over all joints.
      return series.scale * jointDrift(q.col(k), q.col(0));
    }
    case PlotQuantity::Level:
      return series.level;
    default:
      return kNaN;  // A quantity of the live loop only.
  }
}

}  // namespace redlab::gui
