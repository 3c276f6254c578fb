#include "canvas/arm_canvas.h"

#include <QElapsedTimer>
#include <QFocusEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QVariantAnimation>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "canvas/canvas_handles.h"
#include "canvas/canvas_layout.h"
#include "canvas/canvas_legend.h"
#include "canvas/canvas_painter.h"
#include "canvas/workspace_overlay.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {
/// The handles' requests as the canvas's signals, which MainWindow wires to the document.
class CanvasSignals final : public CanvasRequests {
 public:
  explicit CanvasSignals(ArmCanvas& canvas) : canvas_(canvas) {}
  void setTarget(const Eigen::Vector2d& position) override {
    emit canvas_.targetDragRequested(position);
  }
  void setTaskRate(const Eigen::Vector2d& velocity) override {
    emit canvas_.taskRateRequested(velocity);
  }
  void moveObstacle(int index, const Eigen::Vector2d& centre) override {
    emit canvas_.obstacleMoveRequested(index, centre);
  }
  void setObstacleRadius(int index, double radius) override {
    emit canvas_.obstacleRadiusRequested(index, radius);
  }
  void setObstacleVelocity(int index, const Eigen::Vector2d& velocity) override {
    emit canvas_.obstacleVelocityRequested(index, velocity);
  }
  void setJointLimits(int joint, const JointLimits& limits) override {
    emit canvas_.jointLimitsRequested(joint, limits);
  }
  void setJointValue(int joint, double value) override {
    emit canvas_.jointValueRequested(joint, value);
  }
  void holdJoint(int joint) override { emit canvas_.jointHoldRequested(joint); }
  void releaseJoint() override { emit canvas_.jointReleaseRequested(); }
  void setPath(const TrajectoryPath& path) override { emit canvas_.pathRequested(path); }
  void setLinkLength(int joint, double length) override {
    emit canvas_.linkLengthRequested(joint, length);
  }

 private:
  ArmCanvas& canvas_;
};

ArmCanvas::ArmCanvas(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), requests_(std::make_unique<CanvasSignals>(*this)) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
  connect(&document_, &SceneDocument::frameChanged, this, qOverload<>(&QWidget::update));
  connect(&document_, &SceneDocument::trajectoryChanged, this, [this] { pathCache_.invalidate(); });
  connect(&document_, &SceneDocument::sceneChanged, this, qOverload<>(&QWidget::update));
  connect(&document_, &SceneDocument::sceneChanged, this, &ArmCanvas::refreshHover);
  connect(&document_, &SceneDocument::modeChanged, this, &ArmCanvas::refreshHover);
  connect(&document_, &SceneDocument::statusChanged, this, &ArmCanvas::showStatusError);
  bannerFade_ = new QVariantAnimation(this);
  connect(bannerFade_, &QVariantAnimation::valueChanged, this, [this](const QVariant& value) {
    bannerOpacity_ = value.toDouble();
    update();
  });
  connect(bannerFade_, &QVariantAnimation::finished, this, [this] {
    bannerText_.clear();
    bannerOpacity_ = 0.0;
    update();
  });
  buildLegendMenu();
  workspace_ = new WorkspaceOverlay(document_, this);
  overlays_.workspace = workspace_;
  connect(workspace_, &WorkspaceOverlay::changed, this, qOverload<>(&QWidget::update));
}

ArmCanvas::~ArmCanvas() = default;

CanvasRequests& ArmCanvas::requests() const {
  return *requests_;
}

void ArmCanvas::setPoseMode(bool on) {
  poseMode_ = on;
  setCursor(idleCursor());
  update();
}

void ArmCanvas::setShowRates(bool on) {
  overlays_.rates = on;
  update();
}

void ArmCanvas::setLessonMarks(std::vector<LessonHighlight> highlights, bool armLabels,
                               bool ratesHidden) {
  overlays_.highlights = std::move(highlights);
  overlays_.armLabels = armLabels;
  overlays_.ratesHidden = ratesHidden;
  update();
}

void ArmCanvas::setShowManipulability(bool on) {
  overlays_.manipulability = on;
  update();
}

void ArmCanvas::setShowNullSpace(bool on) {
  overlays_.nullSpace = on;
  update();
}

void ArmCanvas::setShowWorkspace(bool reachable, bool singular) {
  workspace_->setShown(reachable, singular);
  // The legend gained or lost rows: a fit view is fitted again clear of it.
  if (viewIsFit_)
    fitToScene();
  update();
}

void ArmCanvas::setPresentation(bool on) {
  presentation_ = on;
  update();
}

void ArmCanvas::fitToScene() {
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  // The reach: the base, the current frame points, and a disc of the arm's fixed length.
  const double reach = std::max(0.2, model.totalLength());
  Eigen::Vector2d low = Eigen::Vector2d::Constant(-0.25 * reach);
  Eigen::Vector2d high = Eigen::Vector2d::Constant(reach);
  low.y() = -0.35 * reach;
  const Eigen::Matrix2Xd points = framePoints(model, q);
  for (int k = 0; k < points.cols(); ++k) {
    low = low.cwiseMin(points.col(k));
    high = high.cwiseMax(points.col(k));
  }
  const Eigen::Vector2d target = document_.target().head<2>();
  low = low.cwiseMin(target);
  high = high.cwiseMax(target);
  if (document_.mode() == RunMode::Rates) {
    // The x-dot arrow is the handle of a velocity exercise: its tip is kept in view too.
    const Eigen::Vector2d tip = taskRateTip(document_);
    low = low.cwiseMin(tip);
    high = high.cwiseMax(tip);
  }
  for (const Obstacle& obstacle : document_.obstacles()) {
    low = low.cwiseMin(obstacle.centre - Eigen::Vector2d::Constant(obstacle.radius));
    high = high.cwiseMax(obstacle.centre + Eigen::Vector2d::Constant(obstacle.radius));
  }
  const Eigen::Vector2d margin = 0.12 * (high - low);
  const Eigen::Vector2d extent = high - low + 2.0 * margin;
  view_.fit(low - margin, high + margin,
            layout().fitArea(legendRect(), QSizeF(extent.x(), extent.y())));
  fitted_ = true;
  viewIsFit_ = true;
  update();
}

QFont ArmCanvas::canvasFont() const {
  return CanvasPainter::canvasFont(font(), style::sizes(presentation_));
}

CanvasLayout ArmCanvas::layout() const {
  return CanvasLayout(size(), canvasFont());
}

QRectF ArmCanvas::legendRect() const {
  if (!overlays_.legend)
    return {};
  const QRectF box =
      layout().legendRect(legendEntries(document_.mode(), workspace_), overlays_.legendCorner);
  return gestures_.state() == Gesture::DraggingLegend
             ? QRectF(gestures_.legendTopLeft(), box.size())
             : box;
}

void ArmCanvas::refreshHover() {
  if (gestures_.holding())
    return;
  if (!underMouse()) {
    hovered_ = {};
    emit hoverTextChanged(QString());
    return;
  }
  const QPointF pixel = gestures_.lastPixel();
  const std::unique_ptr<DragHandle> handle = pickAt(pixel);
  hovered_ = handle ? handle->id() : CanvasHandle{};
  setCursor(handle ? Qt::PointingHandCursor : idleCursor());
  emit hoverTextChanged(hoverText(handle.get(), pixel));
}

void ArmCanvas::leaveEvent(QEvent* event) {
  // The line described where the pointer was on the canvas; off the canvas it says nothing.
  if (!gestures_.holding()) {
    hovered_ = {};
    emit hoverTextChanged(QString());
    update();
  }
  QWidget::leaveEvent(event);
}

QPointF ArmCanvas::targetPixel() const {
  return view_.toPixels(document_.target().head<2>());
}

QPointF ArmCanvas::taskRatePixel() const {
  return view_.toPixels(taskRateTip(document_));
}

QPointF ArmCanvas::obstaclePixel(int index) const {
  return view_.toPixels(document_.obstacles().at(index).centre);
}

QPointF ArmCanvas::jointPixel(int joint) const {
  return view_.toPixels(framePoints(document_.model(), document_.posture()).col(joint));
}

std::unique_ptr<DragHandle> ArmCanvas::pickAt(const QPointF& pixel) const {
  // The legend is drawn over the scene: what it covers cannot be grabbed through it.
  if (legendRect().contains(pixel))
    return nullptr;
  return pickHandle(buildCanvasHandles({document_, view_}, poseMode_, overlays_.armEditing), pixel);
}

CanvasHandle ArmCanvas::handleAt(const QPointF& pixel) const {
  const std::unique_ptr<DragHandle> handle = pickAt(pixel);
  return handle ? handle->id() : CanvasHandle{};
}

Qt::CursorShape ArmCanvas::idleCursor() const {
  if (gestures_.drawing())
    return Qt::CrossCursor;
  return poseMode_ ? Qt::OpenHandCursor : Qt::ArrowCursor;
}

void ArmCanvas::setArmEditing(bool on) {
  if (overlays_.armEditing == on)
    return;
  overlays_.armEditing = on;
  refreshHover();
  update();
}

void ArmCanvas::setDrawingPath(bool on) {
  gestures_.setDrawing(on, *this);
}

void ArmCanvas::paintEvent(QPaintEvent*) {
  QElapsedTimer clock;
  clock.start();
  if (!fitted_)
    fitToScene();
  QPainter painter(this);
  CanvasPainter layers(painter, view_, document_, style::sizes(presentation_), size(), &pathCache_);
  const bool legendCarried = gestures_.state() == Gesture::DraggingLegend;
  CanvasOverlays shown = overlays_;
  shown.legend = overlays_.legend && !legendCarried;
  layers.drawAll(hovered_, shown);
  if (overlays_.legend && legendCarried)
    layers.drawLegendIn(legendRect(), workspace_);
  if (!gestures_.stroke().empty())
    layers.drawStroke(gestures_.stroke());
  if (!bannerText_.isEmpty())
    layers.drawBanner(bannerRect(), bannerText_, bannerOpacity_);
  if (hasFocus()) {
    // Where the keys go (Space, Left, Right, Home, End drive the run from here), in the
    // style's highlight colour, as thick as the lines around it on a projector.
    const double ring = style::sizes(presentation_).focusRing;
    painter.save();
    painter.resetTransform();
    painter.setOpacity(1.0);
    painter.setPen(QPen(palette().color(QPalette::Highlight), ring));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(QRectF(rect()).adjusted(ring / 2, ring / 2, -ring / 2, -ring / 2));
    painter.restore();
  }
  jointLabels_ = layers.placedLabels();
  obstacleLabels_ = layers.obstacleLabels();
  lastPaintMillis_ = 1e-6 * static_cast<double>(clock.nsecsElapsed());
}

void ArmCanvas::mousePressEvent(QMouseEvent* event) {
  gestures_.press(event->button(), event->localPos(), *this);
}

void ArmCanvas::mouseMoveEvent(QMouseEvent* event) {
  gestures_.move(event->localPos(), *this);
}

void ArmCanvas::mouseReleaseEvent(QMouseEvent* event) {
  gestures_.release(event->button(), event->localPos(), *this);
}

void ArmCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  gestures_.doubleClick(event->localPos(), *this);
}

void ArmCanvas::wheelEvent(QWheelEvent* event) {
  gestures_.wheel(event->angleDelta().y() / 120.0, event->position(), *this);
}

// No keyPressEvent: every key the canvas answers is one of the window's actions (View > Fit
// for F, the window's Esc for a drawing), so that Help > Keyboard shortcuts lists it.
void ArmCanvas::focusInEvent(QFocusEvent* event) {
  QWidget::focusInEvent(event);
  update();
}

void ArmCanvas::focusOutEvent(QFocusEvent* event) {
  QWidget::focusOutEvent(event);
  update();
}

void ArmCanvas::resizeEvent(QResizeEvent*) {
  workspace_->setCanvasSize(size());
  if (!fitted_)
    return;
  fitToScene();
}

QString ArmCanvas::hoverText(const DragHandle* handle, const QPointF& pixel) const {
  const Eigen::Vector2d world = view_.toWorld(pixel);
  QString text = QString("x = %1 m, y = %2 m").arg(world.x(), 0, 'f', 3).arg(world.y(), 0, 'f', 3);
  if (handle != nullptr)
    text += handle->describe();
  if (const QString place = workspace_->describe(world); !place.isEmpty())
    text += "  |  " + place;
  return text;
}

}  // namespace redlab::gui
