#pragma once
/// \file
/// The canvas: draws the scene of a SceneDocument in metres (grid, scale bar, arm, target,
/// paths, obstacles with their surfaces of influence, critical points, joint-limit zones,
/// joint rates) and turns mouse gestures into requests. It computes nothing of the scene
/// itself: every drag is emitted as a request, and the canvas redraws from the document.
/// What a press grabs and what its drag asks for are the handles' business (canvas_handles.h);
/// the canvas picks the handle under the press and hands it the gesture. Which gesture is under
/// way (a pan, a handle or the legend in hand, a stroke) is CanvasGestures' state
/// (canvas_gestures.h): the mouse handlers feed it events, and it asks the canvas to act.
///
/// Mouse: drag the target, an obstacle (its body) or its surface-of-influence ring (radius);
/// the wheel over an obstacle changes its radius, elsewhere it zooms; drag the limit and buffer
/// handles of a joint; in pose mode drag a link to set the posture; drag empty space to pan;
/// right-click for a menu (add or remove an obstacle, fit, the legend); drag the legend to
/// another corner. Keys are the window's actions (View > Fit to scene, F, fits the scene clear
/// of the legend) or the canvas's own (L shows or hides the legend); it handles no key itself.
/// While it has the focus it draws a ring in the highlight colour.
///
/// A refused edit or a failing method is also shown on the canvas, as a banner at the top that
/// fades after a few seconds (showBanner()); the status line keeps the full text.

#include <QRectF>
#include <QString>
#include <QWidget>

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "canvas/canvas_gestures.h"
#include "canvas/canvas_handle.h"
#include "canvas/canvas_path_cache.h"
#include "canvas/canvas_style.h"
#include "canvas/view_transform.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/motion/trajectory_path.h"

class QAction;
class QMenu;
class QVariantAnimation;

namespace redlab::gui {

class SceneDocument;
class CanvasLayout;
class CanvasSignals;
class WorkspaceOverlay;

class ArmCanvas : public QWidget, private GestureHost {
  Q_OBJECT

 public:
  /// Rates mode draws x-dot as an arrow this many metres long per m/s.
  static constexpr double kRateArrowScale = redlab::gui::kRateArrowScale;

  explicit ArmCanvas(const SceneDocument& document, QWidget* parent = nullptr);
  ~ArmCanvas() override;

  /// Pose mode: dragging a link sets the posture instead of panning.
  void setPoseMode(bool on);
  bool poseMode() const { return poseMode_; }
  /// Draw the joint rates as arrows with their values (on by default).
  void setShowRates(bool on);
  /// A lesson step's marks (canvas_style.h): halos on what it points at, the arm's labels of
  /// an exercise, and q-dot hidden while an exercise asks for it.
  void setLessonMarks(std::vector<LessonHighlight> highlights, bool armLabels, bool ratesHidden);
  const CanvasOverlays& overlays() const { return overlays_; }
  /// Draw the velocity ellipse at the end-effector (singular values of J_e).
  void setShowManipulability(bool on);
  /// Draw a unit null-space direction of J_e on the joints.
  void setShowNullSpace(bool on);
  /// Shade the reachable workspace and the near-singular points under the arm (View menu).
  void setShowWorkspace(bool reachable, bool singular);
  /// The shading's computation and images (workspace_overlay.h); owned by the canvas.
  const WorkspaceOverlay& workspace() const { return *workspace_; }
  /// Larger lines and labels for a projector.
  void setPresentation(bool on);
  /// The arm is being edited (its tab is shown): the links' far ends become handles of their
  /// lengths, and take a press before anything else there.
  void setArmEditing(bool on);
  bool armEditing() const { return overlays_.armEditing; }
  /// Path > Draw: the next press-drag-release draws a path (then thinned to at most
  /// kMaxDrawnPathPoints points and sent as pathRequested()); off gives up (the window's Esc). Ends
  /// by itself after the stroke, with drawingPathChanged(false).
  void setDrawingPath(bool on);
  bool drawingPath() const { return gestures_.drawing(); }
  /// Shows the whole scene: the arm's reach, the target and the obstacles, clear of the legend.
  void fitToScene();

  /// The legend (the key to the colours): shown or hidden, and the corner it sits in.
  void setLegendVisible(bool on);
  bool legendVisible() const { return overlays_.legend; }
  void setLegendCorner(Qt::Corner corner);
  Qt::Corner legendCorner() const { return overlays_.legendCorner; }
  /// Where the legend is drawn (empty when hidden).
  QRectF legendRect() const;
  /// "Show legend" (key L) and the four corners, for the View menu; the canvas's context menu
  /// shows the same menu. Owned by the canvas.
  QMenu* legendMenu() const { return legendMenu_; }

  /// Shows `text` over the canvas: opaque for bannerHoldMs(), then fading out over
  /// bannerFadeMs(). A new text replaces the one shown and starts the time again.
  void showBanner(const QString& text);
  /// The banner's text while it shows (empty once it has faded).
  QString bannerText() const { return bannerText_; }
  /// Where the banner is drawn (empty when none shows).
  QRectF bannerRect() const;
  /// How long a banner stays and fades (ms); tests shorten them.
  void setBannerTimes(int holdMs, int fadeMs);
  int bannerHoldMs() const { return bannerHoldMs_; }
  int bannerFadeMs() const { return bannerFadeMs_; }

  /// The boxes of the joint-rate (and null-space) labels of the last paint, in pixels.
  const std::vector<QRectF>& jointLabelRects() const { return jointLabels_; }
  /// The boxes of the obstacles' names ("O1") of the last paint, in pixels.
  const std::vector<QRectF>& obstacleLabelRects() const { return obstacleLabels_; }
  const ViewTransform& view() const { return view_; }
  /// The handle under a pixel (what a press there would drag).
  CanvasHandle handleAt(const QPointF& pixel) const;
  /// Pixel positions of things tests and tools point at.
  QPointF targetPixel() const;
  /// Rates mode: the tip of the x-dot arrow (kRateArrowScale metres per m/s).
  QPointF taskRatePixel() const;
  QPointF obstaclePixel(int index) const;
  QPointF jointPixel(int joint) const;
  /// Time the last paint took (ms).
  double lastPaintMillis() const { return lastPaintMillis_; }
  QSize sizeHint() const override { return {900, 700}; }

 signals:
  void targetDragRequested(const Eigen::Vector2d& position);
  void taskRateRequested(const Eigen::Vector2d& velocity);
  void obstacleMoveRequested(int index, const Eigen::Vector2d& centre);
  void obstacleRadiusRequested(int index, double radius);
  /// A thrown obstacle (released while moving), a typed velocity, or 0 to stop it.
  void obstacleVelocityRequested(int index, const Eigen::Vector2d& velocity);
  void addObstacleRequested(const Eigen::Vector2d& centre);
  void removeObstacleRequested(int index);
  void jointLimitsRequested(int joint, const redlab::JointLimits& limits);
  /// Pose mode: one joint's value (the document clamps it to the limits); the live loop
  /// holds the joint still from jointHoldRequested() to jointReleaseRequested().
  void jointValueRequested(int joint, double value);
  void jointHoldRequested(int joint);
  void jointReleaseRequested();
  /// A path drawn, or a path point or the circle dragged (trajectory mode).
  void pathRequested(const redlab::TrajectoryPath& path);
  /// Arm editing: link `joint`'s fixed length l_i (m).
  void linkLengthRequested(int joint, double length);
  void drawingPathChanged(bool on);
  /// A drag began or ended: lets an undo stack merge one drag into one edit.
  void dragStarted();
  void dragFinished();
  /// Text for the status line while hovering ("obstacle 1: r = 0.150 m, clearance 12 mm").
  void hoverTextChanged(const QString& text);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  /// The canvas draws its own focus ring (a plain QWidget gets none from the style): repaint.
  void focusInEvent(QFocusEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  // ---- GestureHost: what the gestures do to the canvas (canvas_gestures.h) ----
  QRectF legendBox() const override { return legendRect(); }
  bool grabHandle(const QPointF& pixel) override;
  void dragHandle(const QPointF& pixel) override;
  void dropHandle(const QPointF& pixel) override;
  void panStarted(bool grip) override;
  void panBy(const QPointF& delta) override;
  void panEnded() override;
  void legendGrabbed() override;
  void legendMoved() override;
  void legendDropped(const QRectF& box) override;
  void hover(const QPointF& pixel) override;
  void drawingChanged(bool on) override;
  void strokeChanged() override;
  void strokeFinished(std::vector<Eigen::Vector2d> stroke) override;
  void doubleClicked(const QPointF& pixel) override;
  void wheelTurned(double notches, const QPointF& pixel) override;

  /// Where the handles send their requests: this canvas's signals.
  CanvasRequests& requests() const;
  /// The handle a press at `pixel` grabs, built afresh from the scene (null: none in reach).
  std::unique_ptr<DragHandle> pickAt(const QPointF& pixel) const;
  /// The status line for the mouse at `pixel`, over `handle` (null: over nothing).
  QString hoverText(const DragHandle* handle, const QPointF& pixel) const;
  /// The cursor over empty canvas.
  Qt::CursorShape idleCursor() const;
  /// The canvas's text at the current size (presentation or not).
  QFont canvasFont() const;
  /// Where the legend, the scale bar and a banner go at the canvas's size and font.
  CanvasLayout layout() const;
  /// The hover line and the hovered handle for the scene as it now is (after a new scene or
  /// mode: the old text would describe what is no longer there).
  void refreshHover();
  /// A failing method or another error in the document's status: the banner shows it once.
  void showStatusError();
  void buildLegendMenu();

  const SceneDocument& document_;
  ViewTransform view_;
  /// The mouse's gesture under way; it reads view_, declared before it.
  CanvasGestures gestures_{view_};
  CanvasPathCache pathCache_;  ///< The run's thinned path, kept between paints
  bool fitted_{false};
  /// The view is the one fitToScene() chose (no pan or zoom since): a change of the legend
  /// fits again, so that the legend stays clear of the scene.
  bool viewIsFit_{false};
  bool poseMode_{false};
  CanvasOverlays overlays_{};
  WorkspaceOverlay* workspace_{nullptr};
  bool presentation_{false};
  CanvasHandle hovered_{};
  /// The handle in hand between press and release (null otherwise).
  std::unique_ptr<DragHandle> dragged_;
  /// Turns the handles' requests into this canvas's signals.
  std::unique_ptr<CanvasSignals> requests_;
  double lastPaintMillis_{0.0};
  std::vector<QRectF> jointLabels_;
  std::vector<QRectF> obstacleLabels_;

  QMenu* legendMenu_{nullptr};
  QAction* legendAction_{nullptr};
  std::vector<std::pair<Qt::Corner, QAction*>> cornerActions_;

  QString bannerText_;
  double bannerOpacity_{0.0};
  int bannerHoldMs_{4000};
  int bannerFadeMs_{1500};
  QVariantAnimation* bannerFade_{nullptr};
  /// The error status the banner last showed (cleared when the status is no longer an error).
  QString lastStatusError_;
};

}  // namespace redlab::gui
