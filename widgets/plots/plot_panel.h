#pragma once
/// \file
/// The plots under the arm: joint positions, joint rates, end-effector position and velocity
/// and the tracking error against time, one QCustomPlot per tab. Live mode shows the last
/// SceneDocument::kTraceSeconds of the live trace; trajectory mode shows the whole planned run
/// with a vertical line at the timeline cursor. In compare mode every plot also shows each
/// ghost arm's curves (its live trace, or its own run) in the ghost's colour and line style as
/// the canvas draws it, with one legend entry per ghost.
///
/// The panel only reads the document. Its replots are coalesced by one timer (at most 30 Hz)
/// and only the visible tab is redrawn, so a running live loop never replots per frame.
///
/// A planned run is drawn decimated (series_decimation.h): at most kPointsPerPixelColumn points
/// per pixel column of the plot, every column's extremes kept, so that a run of 10^6 steps
/// replots in milliseconds and looks as it would with every sample. The curves are decimated
/// again when the plot changes width or the time axis is zoomed or panned; the cursor line and
/// cursorValue() read the run's history itself.

#include <QString>
#include <QTimer>
#include <QWidget>

#include <array>
#include <vector>

#include "document/scene_document.h"
#include "plots/plot_series.h"
#include "redlab/kinematics/arm_model.h"

class QCustomPlot;
class QCPItemStraightLine;
class QTabWidget;

namespace redlab::gui {

/// The quantities the panel plots, in the order of its tabs.
enum class PlotKind { JointPositions, JointRates, Position, Velocity, TrackingError };

class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  /// Number of PlotKind values (and tabs).
  static constexpr int kPlotCount = 5;
  /// Shortest time between two replots (ms): 30 Hz is smooth enough for plots and leaves the
  /// frame time to the solver and the canvas.
  static constexpr int kReplotIntervalMs = 33;
  /// A PNG export's size in pixels: a 16:9 slide, whatever the panel's shape on screen.
  static constexpr int kExportWidth = 1600;
  static constexpr int kExportHeight = 900;
  /// A PNG export lays the plot out at (kExportWidth, kExportHeight) / kExportScale and draws
  /// it this much larger, so its text is as large on the slide as on a 1280 px screen.
  static constexpr double kExportScale = 1.25;

  /// Plots `document`, which must outlive the panel.
  explicit PlotPanel(const SceneDocument& document, QWidget* parent = nullptr);

  /// The plot of one quantity (owned by the panel).
  QCustomPlot* plot(PlotKind kind) const;
  /// The vertical timeline-cursor line of one plot (shown in trajectory mode only).
  QCPItemStraightLine* cursorLine(PlotKind kind) const;
  /// Brings the tab of `kind` to the front.
  void showPlot(PlotKind kind);
  /// Writes one plot to `path` as PNG (kExportWidth x kExportHeight pixels) or PDF (the same
  /// 16:9 shape), chosen by the suffix. Returns an empty string on success, else a sentence
  /// that names the path and the problem.
  QString exportPlot(PlotKind kind, const QString& path);
  /// The line over an exported plot: the scene's title, the method and the time shown
  /// ("Example 2.6 (PRR) - cc - t = 3.20 s"), so that a slide says what it is.
  QString exportTitle() const;
  /// The quantity whose tab is in front.
  PlotKind shownPlot() const;
  /// Writes the plot in front, as exportPlot() does (File > Export plot).
  QString exportShownPlot(const QString& path) { return exportPlot(shownPlot(), path); }
  /// Updates the data of every plot from the document at once and replots the visible one,
  /// without waiting for the replot timer (for tests and before an export).
  void refreshNow();
  /// The value that graph `graph` of the plot of `kind` shows at the timeline cursor, read from
  /// the run's history (not from the decimated points drawn). NaN outside trajectory mode,
  /// for a graph that does not exist, and where that graph's run has no sample at the cursor.
  double cursorValue(PlotKind kind, int graph) const;

 protected:
  void showEvent(QShowEvent* event) override;
  /// Replots: the plots fit their ticks, titles and legend to their new height as they are laid
  /// out (plot_style.h).
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// What decides the set of graphs: joint types, task dimension, run mode and the ghosts.
  struct Layout {
    std::vector<JointType> joints{};
    int taskDimension{0};
    bool trajectory{false};
    std::vector<QString> ghosts{};  ///< Labels of the compare-mode ghosts, in their order.
    /// A planned run along a path (polyline or circle): the joint plot adds |q - q_1|, the
    /// drift once the path closes.
    bool cyclic{false};
    /// The method's joint-rate bounds (sns), drawn on the rate plot; empty for other methods.
    std::vector<double> rateBounds{};
    bool operator==(const Layout& other) const;
  };

  Layout currentLayout() const;
  /// Recreates the graphs of every plot for `layout` (names, units, pens).
  void rebuildGraphs(const Layout& layout);
  /// The rate plot's horizontal lines at +-q-dot_max of a method with rate bounds (sns).
  void addRateBoundGraphs(const Layout& layout);
  /// Appends to every plot the ghosts' copies of the scene's graphs, in each ghost's style.
  void addGhostGraphs(const std::vector<QString>& labels);
  /// Rebuilds the graphs if the layout changed, then marks every plot stale.
  void sceneOrModeChanged();
  void markAllStale();
  /// Starts the replot timer unless a replot is already pending.
  void scheduleReplot();
  /// The timer's work: the visible plot's data if stale, its cursor line, one replot.
  void replotVisible();
  void updateData(int index);
  void updateLiveData(int index);
  /// A new run: the whole of it on the time axis, the value axis fitted, the curves decimated.
  void updateTrajectoryData(int index);
  /// The same run over the time axis as it now is (zoomed, panned or resized): the curves
  /// decimated again for `columns` pixel columns (0: the plot's own width), the axes kept.
  void resampleTrajectoryData(int index, int columns = 0);
  /// Sets the time axis without taking it for a zoom by the user.
  void setTimeRange(int index, double lower, double upper);
  /// The pixel columns of a plot's axis rect (device pixels), what its curves are decimated for.
  int pixelColumns(int index) const;
  /// The planned run that `series` reads (the scene's, or its ghost's), or null if it has none.
  const TrajectoryHistory* runOf(const PlotSeries& series) const;
  void updateCursorLines();
  bool showsTrajectory() const;

  const SceneDocument& document_;
  QTabWidget* tabs_{nullptr};
  std::array<QCustomPlot*, kPlotCount> plots_{};
  std::array<QCPItemStraightLine*, kPlotCount> cursorLines_{};
  /// What each graph of each plot shows, in the order of the plot's graphs.
  std::array<std::vector<PlotSeries>, kPlotCount> series_{};
  /// A plot whose data no longer matches the document; refreshed when it is next shown.
  std::array<bool, kPlotCount> stale_{};
  /// A plot whose decimated curves no longer suit its width or time range (the run is the same).
  std::array<bool, kPlotCount> resample_{};
  /// The pixel columns each plot's curves were last decimated for.
  std::array<int, kPlotCount> decimatedColumns_{};
  /// True while the panel itself sets a time axis (not a zoom or pan by the user).
  bool settingTimeRange_{false};
  Layout layout_{};
  QTimer replotTimer_;
};

}  // namespace redlab::gui
