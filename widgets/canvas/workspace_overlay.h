#pragma once
/// \file
/// View > Workspace and View > Singularities: the reachable workspace of
/// the document's arm within its joint limits as a faint fill under the arm, and where a
/// posture reaching a point has sigma_min(J_e) below kSingularityThreshold as a hatch.
///
/// The rasters come from the core (computeWorkspaceMap(), redlab/workspace_map.h) on a worker
/// thread, as SceneDocument runs a long plan: the thread works on its own copy of the arm and
/// an atomic cancel flag, and hands its map and images back through a queued call. One
/// computation runs at a time; a newer request cancels it and starts when it has ended. The
/// last finished map is kept with what it was computed from (the joints' types, lengths and
/// limits, and the cells per side), so that a scene change that leaves those alone (a target,
/// a posture, an obstacle, a limit's buffer) computes nothing. While hidden, nothing is
/// computed; while a computation runs, the previous image (if any) is drawn with a short note.

#include <QBrush>
#include <QImage>
#include <QObject>
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

#include "canvas/view_transform.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/workspace_map.h"

namespace redlab::gui {

class SceneDocument;

/// A row of the canvas legend for the shading: its swatch and its text.
struct WorkspaceLegendRow {
  QBrush swatch;
  QString text;
};

class WorkspaceOverlay : public QObject {
  Q_OBJECT

 public:
  /// sigma_min(J_e) below this (m) marks a point near-singular (the core's default).
  static constexpr double kSingularityThreshold = WorkspaceMapOptions{}.singularityThreshold;
  /// The note beside the scale bar while a computation runs.
  static constexpr const char* kComputingNote = "computing workspace…";

  /// Follows `document`'s arm; `parent` (the canvas) owns it.
  explicit WorkspaceOverlay(const SceneDocument& document, QObject* parent = nullptr);
  /// Cancels a computation in flight and waits for its thread: none outlives the overlay.
  ~WorkspaceOverlay() override;

  /// What is drawn: the reachable fill, the singular hatch, both or neither. Showing either
  /// computes the map if the kept one is not for the current arm; hiding both stops drawing
  /// (a computation in flight finishes into the cache).
  void setShown(bool reachable, bool singular);
  bool showsReachable() const { return showReachable_; }
  bool showsSingular() const { return showSingular_; }
  bool shown() const { return showReachable_ || showSingular_; }

  /// The canvas's size in pixels, from which the cells per side follow (cellsFor()).
  void setCanvasSize(const QSize& size);
  /// Cells per side for a canvas of `size` pixels: 256, 384 or 512 from its longer side (below
  /// 1000 px, below 1500 px, else), a cell at most about 2-3 pixels where the reach disc fills
  /// the canvas.
  static int cellsFor(const QSize& size);
  int cells() const { return cells_; }

  /// A map is on its way: a computation runs, or a newer one waits for a cancelled one to end
  /// (the previous image is drawn meanwhile).
  bool computing() const;
  /// The last finished map (complete = false before the first one).
  const WorkspaceMap& map() const { return map_; }
  /// Why the current arm has no map (the core refused it), else empty.
  const QString& problem() const { return problem_; }
  /// The reachable cells as a faint fill, a cell a pixel, row 0 at the top (null before a map).
  const QImage& reachableImage() const { return reachableImage_; }
  /// Maps installed, and computations dropped (cancelled or made stale by a newer request).
  int installedMaps() const { return installed_; }
  int droppedComputations() const { return dropped_; }

  /// Draws what is shown through `view` on a viewport of `size` pixels: the images scaled to
  /// the world square of the map, and the computing note. Draws nothing while hidden.
  void paint(QPainter& painter, const ViewTransform& view, const QSize& size) const;
  /// The legend's rows for what is shown (none while hidden).
  std::vector<WorkspaceLegendRow> legendRows() const;
  /// For the canvas's hover line: what the shown map says of the world point `p` ("out of
  /// reach", "reachable", "near-singular ..."), or empty while hidden or without a map.
  QString describe(const Eigen::Vector2d& p) const;

 signals:
  /// A new map was installed, or the shading or the note changed: the canvas repaints.
  void changed();

 private:
  /// What a map is computed from.
  struct Key {
    ArmModel arm;
    int cells{0};
    bool operator==(const Key& other) const;
  };
  struct Result;
  struct Worker;

  /// Requests the map of the document's current arm unless it is kept or being computed.
  void refresh();
  void startWorker(Key key);
  /// On the GUI thread, once the worker has produced `result`.
  void workerFinished(std::shared_ptr<Result> result);
  Key currentKey() const;
  /// The fill and the hatch as shown, for the map drawn on `square` (pixels), cut to `visible`.
  QImage shadingLayer(const QRectF& square, const QRect& visible) const;

  const SceneDocument& document_;
  bool showReachable_{false};
  bool showSingular_{false};
  int cells_{256};
  /// The kept map, its images and what it was computed from.
  std::optional<Key> mapKey_;
  WorkspaceMap map_{};
  QImage reachableImage_;
  QImage singularMask_;
  QString problem_;
  std::unique_ptr<Worker> worker_;
  /// The request to start when the cancelled computation in flight has ended.
  std::optional<Key> nextKey_;
  int installed_{0};
  int dropped_{0};
  /// The shading of the last paint in viewport pixels (the visible part of the map), and what
  /// it was drawn for (a pan or zoom redraws it; a plain repaint does not).
  mutable QImage layer_;
  mutable QRectF layerMapRect_;
  mutable QRect layerVisible_;
  mutable int layerStamp_{-1};
  mutable int layerKinds_{0};
};

}  // namespace redlab::gui
