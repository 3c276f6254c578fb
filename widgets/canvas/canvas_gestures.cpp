#include "canvas/canvas_gestures.h"

#include <utility>

namespace redlab::gui {

void CanvasGestures::press(Qt::MouseButton button, const QPointF& pixel, GestureHost& host) {
  if (state_ == Gesture::AwaitingStroke) {
    lastPixel_ = pixel;
    if (button == Qt::LeftButton) {
      stroke_ = {view_.toWorld(pixel)};
      state_ = Gesture::Stroking;
    }
    return;
  }
  // A second button while one is held starts nothing: the first gesture goes on.
  if (state_ != Gesture::Idle)
    return;
  lastPixel_ = pixel;
  if (button == Qt::MiddleButton) {
    state_ = Gesture::Panning;
    heldButton_ = button;
    host.panStarted(false);
    return;
  }
  if (button != Qt::LeftButton)
    return;  // the right button opens the context menu, not a gesture
  heldButton_ = button;
  const QRectF legend = host.legendBox();
  if (legend.contains(pixel)) {
    // The legend is carried to another corner; where it is dropped decides which.
    legendTopLeft_ = legend.topLeft();
    legendGrip_ = pixel - legendTopLeft_;
    state_ = Gesture::DraggingLegend;
    host.legendGrabbed();
    return;
  }
  // In the dragging state before the handle is pressed: what the press asks of the scene must
  // not re-pick the hovered handle under the pointer.
  state_ = Gesture::DraggingHandle;
  if (host.grabHandle(pixel))
    return;
  state_ = Gesture::Panning;
  host.panStarted(true);
}

void CanvasGestures::move(const QPointF& pixel, GestureHost& host) {
  switch (state_) {
    case Gesture::AwaitingStroke:
      return;
    case Gesture::Stroking:
      if (view_.toPixels((view_.toWorld(pixel) - stroke_.back()).norm()) >= kStrokeSpacing) {
        stroke_.push_back(view_.toWorld(pixel));
        host.strokeChanged();
      }
      return;
    case Gesture::DraggingLegend:
      legendTopLeft_ = pixel - legendGrip_;
      host.legendMoved();
      return;
    case Gesture::Panning: {
      const QPointF delta = pixel - lastPixel_;
      lastPixel_ = pixel;
      host.panBy(delta);
      return;
    }
    case Gesture::DraggingHandle:
      lastPixel_ = pixel;
      host.dragHandle(pixel);
      return;
    case Gesture::Idle:
      lastPixel_ = pixel;
      host.hover(pixel);
      return;
  }
}

void CanvasGestures::release(Qt::MouseButton button, const QPointF& pixel, GestureHost& host) {
  if (state_ == Gesture::Stroking && button == Qt::LeftButton) {
    stroke_.push_back(view_.toWorld(pixel));
    std::vector<Eigen::Vector2d> stroke = std::move(stroke_);
    stroke_.clear();
    state_ = Gesture::Idle;
    host.drawingChanged(false);
    host.strokeFinished(std::move(stroke));
    return;
  }
  if (holding() && button == heldButton_)
    finishHeld(pixel, host);
}

void CanvasGestures::finishHeld(const QPointF& pixel, GestureHost& host) {
  heldButton_ = Qt::NoButton;
  switch (state_) {
    case Gesture::DraggingLegend: {
      const QRectF box = host.legendBox();  // where it was carried
      state_ = Gesture::Idle;
      lastPixel_ = pixel;
      host.legendDropped(box);
      return;
    }
    case Gesture::Panning:
      state_ = Gesture::Idle;
      host.panEnded();
      return;
    case Gesture::DraggingHandle:
      // Let go while still held: what the release asks of the scene must not re-pick either.
      host.dropHandle(pixel);
      state_ = Gesture::Idle;
      return;
    default:
      return;
  }
}

void CanvasGestures::doubleClick(const QPointF& pixel, GestureHost& host) {
  if (!holding())
    host.doubleClicked(pixel);
}

void CanvasGestures::wheel(double notches, const QPointF& pixel, GestureHost& host) {
  host.wheelTurned(notches, pixel);
}

void CanvasGestures::setDrawing(bool on, GestureHost& host) {
  if (drawing() == on)
    return;
  if (holding())
    finishHeld(lastPixel_, host);
  stroke_.clear();
  state_ = on ? Gesture::AwaitingStroke : Gesture::Idle;
  host.drawingChanged(on);
}

}  // namespace redlab::gui
