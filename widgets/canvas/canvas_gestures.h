#pragma once
/// \file
/// The canvas's mouse input as one state machine: which gesture is under way (none, a pan, a
/// handle or the legend in hand, a path being drawn) and what a press, a move, a release, a
/// double click or a wheel turn does in it, one transition function per event. ArmCanvas's
/// mouse handlers only feed events in; what a gesture does to the scene or the view the machine
/// asks of a GestureHost (the canvas), so the transitions are tested without a widget.

#include <QPointF>
#include <QRectF>

#include <vector>

#include <Eigen/Core>

#include "canvas/view_transform.h"

namespace redlab::gui {

/// What the mouse is doing on the canvas.
enum class Gesture {
  Idle,            ///< Nothing held: moves hover.
  Panning,         ///< Empty canvas (left button) or anywhere (middle) held: moves pan the view.
  DraggingHandle,  ///< A handle held: moves drag it, the release lets it go.
  DraggingLegend,  ///< The legend held: moves carry it, the release drops it in a corner.
  AwaitingStroke,  ///< Path > Draw is on: the next left press starts a stroke.
  Stroking,        ///< A stroke under way: moves add points, the release finishes the path.
};

/// What the gesture machine asks of the canvas: what is under the pointer, and what to do.
class GestureHost {
 public:
  virtual ~GestureHost() = default;
  /// The legend's box as drawn now (empty when hidden); while it is carried, where it is.
  virtual QRectF legendBox() const = 0;
  /// Picks the handle under `pixel` and presses it; false when there is none.
  virtual bool grabHandle(const QPointF& pixel) = 0;
  /// Drags the handle in hand to `pixel`.
  virtual void dragHandle(const QPointF& pixel) = 0;
  /// Drags the handle in hand to `pixel` a last time and lets it go.
  virtual void dropHandle(const QPointF& pixel) = 0;
  /// A pan began; `grip` shows the closed hand (a left-button pan of empty canvas).
  virtual void panStarted(bool grip) = 0;
  /// Moves the view by `delta` pixels.
  virtual void panBy(const QPointF& delta) = 0;
  virtual void panEnded() = 0;
  /// The legend was taken, moved (repaint it where legendBox() says) or dropped at `box`.
  virtual void legendGrabbed() = 0;
  virtual void legendMoved() = 0;
  virtual void legendDropped(const QRectF& box) = 0;
  /// The pointer moves over the canvas with nothing held.
  virtual void hover(const QPointF& pixel) = 0;
  /// Path > Draw was switched on or off.
  virtual void drawingChanged(bool on) = 0;
  /// The stroke gained a point (repaint it).
  virtual void strokeChanged() = 0;
  /// The stroke is done (world points as the mouse gave them); drawing is already off.
  virtual void strokeFinished(std::vector<Eigen::Vector2d> stroke) = 0;
  /// A double click at `pixel` with nothing held.
  virtual void doubleClicked(const QPointF& pixel) = 0;
  /// The wheel turned `notches` (positive away from the user) over `pixel`.
  virtual void wheelTurned(double notches, const QPointF& pixel) = 0;
};

class CanvasGestures {
 public:
  /// A stroke keeps a point per this many pixels of travel: enough for the thinning, few for a
  /// long stroke.
  static constexpr double kStrokeSpacing = 2.0;

  /// The machine for a canvas whose pixels map to the world through `view` (the canvas's own,
  /// which must outlive the machine: a stroke is kept in metres, so a zoom keeps it in place).
  explicit CanvasGestures(const ViewTransform& view) : view_(view) {}

  Gesture state() const { return state_; }
  /// A button is held for a pan, a handle or the legend (hovering waits until it is released).
  bool holding() const {
    return state_ == Gesture::Panning || state_ == Gesture::DraggingHandle ||
           state_ == Gesture::DraggingLegend;
  }
  /// Path > Draw is on, a stroke begun or not.
  bool drawing() const { return state_ == Gesture::AwaitingStroke || state_ == Gesture::Stroking; }
  /// Where the pointer was last seen pressing, hovering, panning or dragging.
  QPointF lastPixel() const { return lastPixel_; }
  /// While the legend is carried: its top-left corner.
  QPointF legendTopLeft() const { return legendTopLeft_; }
  /// The stroke drawn so far, world points (empty unless Stroking).
  const std::vector<Eigen::Vector2d>& stroke() const { return stroke_; }

  /// A button went down at `pixel`: starts a pan, a handle's or the legend's drag, or a stroke.
  void press(Qt::MouseButton button, const QPointF& pixel, GestureHost& host);
  /// The pointer moved to `pixel`: hovers, pans, drags or extends the stroke.
  void move(const QPointF& pixel, GestureHost& host);
  /// A button came up at `pixel`: ends the gesture that button began.
  void release(Qt::MouseButton button, const QPointF& pixel, GestureHost& host);
  /// A double click at `pixel`: passed on unless a button is held.
  void doubleClick(const QPointF& pixel, GestureHost& host);
  /// A wheel turn: passed on in every state (it zooms or resizes, and holds nothing).
  void wheel(double notches, const QPointF& pixel, GestureHost& host);
  /// Path > Draw on or off. Switched on while a button is held, the gesture ends first as its
  /// release would; switched off, a stroke under way is dropped.
  void setDrawing(bool on, GestureHost& host);

 private:
  /// Ends a pan, a handle's or the legend's drag at `pixel`, as their button's release does.
  void finishHeld(const QPointF& pixel, GestureHost& host);

  const ViewTransform& view_;
  Gesture state_{Gesture::Idle};
  /// The button that began the held gesture: only its release ends it.
  Qt::MouseButton heldButton_{Qt::NoButton};
  QPointF lastPixel_{};
  QPointF legendTopLeft_{};
  /// Where in the legend it was taken: it moves with the pointer by that offset.
  QPointF legendGrip_{};
  std::vector<Eigen::Vector2d> stroke_;
};

}  // namespace redlab::gui
