// ArmCanvas as the host of its gesture machine (canvas_gestures.h): what a pan, a handle's or
// the legend's drag, a stroke, a double click and a wheel turn do to the view and the scene.
#include <QPainter>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_handles.h"
#include "canvas/canvas_layout.h"
#include "document/scene_document.h"
#include "redlab/motion/path_simplification.h"

namespace redlab::gui {
namespace {

// The wheel over empty canvas zooms by this per notch.
constexpr double kZoomStep = 1.15;
// A drawn stroke ending this close (pixels) to the path's start x_1 is closed onto it.
constexpr double kCloseStrokePixels = 12.0;

}  // namespace

void ArmCanvas::drawingChanged(bool on) {
  setCursor(idleCursor());
  if (on)
    emit hoverTextChanged("Draw a path: press and drag from near the end-effector; Esc: cancel");
  update();
  emit drawingPathChanged(on);
}

void ArmCanvas::strokeChanged() {
  update();
}

void ArmCanvas::strokeFinished(std::vector<Eigen::Vector2d> stroke) {
  // Thinned to what a pixel and a half can tell apart on screen, at most 64 points.
  std::vector<Eigen::Vector2d> points =
      simplifyStroke(stroke, kMaxDrawnPathPoints, view_.toWorld(1.5));
  if (points.size() < 2) {
    showBanner("Draw a path: press, then drag the mouse before you let go");
    return;
  }
  // A stroke that ends where the path starts closes it exactly: the run then asks the
  // repeatability question (does q come back?), as a circle does.
  const Eigen::Vector2d start = document_.session().pathStart();
  if (view_.toPixels((points.back() - start).norm()) <= kCloseStrokePixels)
    points.back() = start;
  TrajectoryPath path;
  path.type = PathType::Polyline;
  path.points = std::move(points);
  emit pathRequested(path);
}

bool ArmCanvas::grabHandle(const QPointF& pixel) {
  dragged_ = pickAt(pixel);
  if (!dragged_)
    return false;
  dragged_->press(pixel, requests());
  emit dragStarted();
  return true;
}

void ArmCanvas::dragHandle(const QPointF& pixel) {
  dragged_->dragTo(pixel, requests());
  // The dragged value as it changes: students read the target or radius off the status line.
  emit hoverTextChanged(hoverText(dragged_.get(), pixel));
}

void ArmCanvas::dropHandle(const QPointF& pixel) {
  dragged_->dragTo(pixel, requests());
  dragged_->release(requests());
  dragged_.reset();
  emit dragFinished();
}

void ArmCanvas::panStarted(bool grip) {
  if (grip)
    setCursor(Qt::ClosedHandCursor);
}

void ArmCanvas::panBy(const QPointF& delta) {
  view_.pan(delta);
  viewIsFit_ = false;
  update();
}

void ArmCanvas::panEnded() {
  setCursor(idleCursor());
}

void ArmCanvas::legendGrabbed() {
  setCursor(Qt::ClosedHandCursor);
}

void ArmCanvas::legendMoved() {
  update();
}

void ArmCanvas::legendDropped(const QRectF& box) {
  setLegendCorner(layout().cornerNearest(box));
  setCursor(idleCursor());
  refreshHover();
}

void ArmCanvas::hover(const QPointF& pixel) {
  const std::unique_ptr<DragHandle> handle = pickAt(pixel);
  const CanvasHandle hovered = handle ? handle->id() : CanvasHandle{};
  if (!(hovered == hovered_)) {
    hovered_ = hovered;
    setCursor(handle ? Qt::PointingHandCursor : idleCursor());
    update();
  }
  QString text = hoverText(handle.get(), pixel);
  if (legendRect().contains(pixel))
    text += "  |  legend: drag it to another corner; L hides it";
  emit hoverTextChanged(text);
}

void ArmCanvas::doubleClicked(const QPointF& pixel) {
  if (!pickAt(pixel))
    fitToScene();
}

void ArmCanvas::wheelTurned(double notches, const QPointF& pixel) {
  if (notches == 0.0)
    return;
  const std::unique_ptr<DragHandle> handle = pickAt(pixel);
  if (handle && handle->takesWheel()) {
    // One notch is one edit, like one drag.
    emit dragStarted();
    handle->turnWheel(notches, requests());
    emit dragFinished();
    return;
  }
  view_.zoom(std::pow(kZoomStep, notches), pixel);
  viewIsFit_ = false;
  update();
}

}  // namespace redlab::gui
