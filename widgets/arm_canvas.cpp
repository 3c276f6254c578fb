#include "arm_canvas.h"

#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <memory>

#include "canvas_handles.h"
#include "canvas_painter.h"
#include "number_list.h"
#include "redlab/kinematics.h"
#include "scene_document.h"

namespace redlab::gui {
namespace {
// The wheel over empty canvas zooms by this per notch.
constexpr double kZoomStep = 1.15;
}  // namespace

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
  void setPosture(const Eigen::VectorXd& q) override { emit canvas_.postureRequested(q); }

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
  connect(&document_, &SceneDocument::sceneChanged, this, qOverload<>(&QWidget::update));
}

ArmCanvas::~ArmCanvas() = default;

void ArmCanvas::setPoseMode(bool on) {
  poseMode_ = on;
  setCursor(idleCursor());
  update();
}

void ArmCanvas::setShowRates(bool on) {
  overlays_.rates = on;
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
  for (const Obstacle& obstacle : document_.obstacles()) {
    low = low.cwiseMin(obstacle.centre - Eigen::Vector2d::Constant(obstacle.radius));
    high = high.cwiseMax(obstacle.centre + Eigen::Vector2d::Constant(obstacle.radius));
  }
  const Eigen::Vector2d margin = 0.12 * (high - low);
  view_.fit(low - margin, high + margin, QSizeF(width(), height()));
  fitted_ = true;
  update();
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
  return pickHandle(buildCanvasHandles({document_, view_}, poseMode_), pixel);
}

CanvasHandle ArmCanvas::handleAt(const QPointF& pixel) const {
  const std::unique_ptr<DragHandle> handle = pickAt(pixel);
  return handle ? handle->id() : CanvasHandle{};
}

Qt::CursorShape ArmCanvas::idleCursor() const {
  return poseMode_ ? Qt::OpenHandCursor : Qt::ArrowCursor;
}

void ArmCanvas::paintEvent(QPaintEvent*) {
  QElapsedTimer clock;
  clock.start();
  if (!fitted_)
    fitToScene();
  QPainter painter(this);
  CanvasPainter(painter, view_, document_, style::sizes(presentation_), size())
      .drawAll(hovered_, overlays_);
  lastPaintMillis_ = 1e-6 * static_cast<double>(clock.nsecsElapsed());
}

void ArmCanvas::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->localPos();
  if (event->button() == Qt::MiddleButton) {
    panning_ = true;
    return;
  }
  if (event->button() != Qt::LeftButton)
    return;
  dragged_ = pickAt(event->localPos());
  if (!dragged_) {
    panning_ = true;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  dragged_->press(event->localPos(), *requests_);
  emit dragStarted();
}

void ArmCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pixel = event->localPos();
  if (panning_) {
    view_.pan(pixel - lastMouse_);
    lastMouse_ = pixel;
    update();
    return;
  }
  lastMouse_ = pixel;
  if (dragged_) {
    dragged_->dragTo(pixel, *requests_);
    // The dragged value as it changes: students read the target or radius off the status line.
    emit hoverTextChanged(hoverText(dragged_.get(), pixel));
    return;
  }
  const std::unique_ptr<DragHandle> handle = pickAt(pixel);
  const CanvasHandle hovered = handle ? handle->id() : CanvasHandle{};
  if (!(hovered == hovered_)) {
    hovered_ = hovered;
    setCursor(handle ? Qt::PointingHandCursor : idleCursor());
    update();
  }
  emit hoverTextChanged(hoverText(handle.get(), pixel));
}

void ArmCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    setCursor(idleCursor());
    return;
  }
  if (dragged_) {
    dragged_->dragTo(event->localPos(), *requests_);
    dragged_->release(*requests_);
    dragged_.reset();
    emit dragFinished();
  }
}

void ArmCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!pickAt(event->localPos()))
    fitToScene();
}

void ArmCanvas::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0.0)
    return;
  const std::unique_ptr<DragHandle> handle = pickAt(event->position());
  if (handle && handle->takesWheel()) {
    // One notch is one edit, like one drag.
    emit dragStarted();
    handle->turnWheel(notches, *requests_);
    emit dragFinished();
    return;
  }
  view_.zoom(std::pow(kZoomStep, notches), event->position());
  update();
}

void ArmCanvas::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_F) {
    fitToScene();
    return;
  }
  QWidget::keyPressEvent(event);
}

void ArmCanvas::contextMenuEvent(QContextMenuEvent* event) {
  const CanvasHandle handle = handleAt(event->pos());
  const Eigen::Vector2d world = view_.toWorld(event->pos());
  QMenu menu(this);
  if (handle.isObstacle()) {
    const int index = handle.index;
    menu.addAction(QString("Remove obstacle O%1").arg(index + 1),
                   [this, index] { emit removeObstacleRequested(index); });
    const Eigen::Vector2d velocity = document_.obstacles()[index].velocity;
    menu.addAction(QString("Set velocity of O%1…").arg(index + 1), [this, index, velocity] {
      bool ok = false;
      const QString text = QInputDialog::getText(
          this, "Obstacle velocity",
          QString("Velocity of O%1, x-dot_o = (vx, vy) in m/s (it enters Eq. 2.106):")
              .arg(index + 1),
          QLineEdit::Normal, formatNumberList(velocity), &ok);
      if (!ok)
        return;
      const NumberListParse parsed = parseNumberList(text, 2, false, /*anySign=*/true);
      if (parsed.problem.isEmpty())
        emit obstacleVelocityRequested(index, Eigen::Vector2d(parsed.values[0], parsed.values[1]));
      else
        emit hoverTextChanged("Obstacle velocity refused: " + parsed.problem);
    });
    if (velocity.squaredNorm() > 0.0)
      menu.addAction(QString("Stop O%1").arg(index + 1), [this, index] {
        emit obstacleVelocityRequested(index, Eigen::Vector2d::Zero());
      });
  } else {
    menu.addAction("Add obstacle here", [this, world] { emit addObstacleRequested(world); });
  }
  menu.addAction("Move target here", [this, world] { emit targetDragRequested(world); });
  menu.addSeparator();
  menu.addAction("Fit to scene\tF", [this] { fitToScene(); });
  menu.exec(event->globalPos());
}

void ArmCanvas::resizeEvent(QResizeEvent*) {
  if (!fitted_)
    return;
  fitToScene();
}

QString ArmCanvas::hoverText(const DragHandle* handle, const QPointF& pixel) const {
  const Eigen::Vector2d world = view_.toWorld(pixel);
  QString text = QString("x = %1 m, y = %2 m").arg(world.x(), 0, 'f', 3).arg(world.y(), 0, 'f', 3);
  if (handle != nullptr)
    text += handle->describe();
  return text;
}

}  // namespace redlab::gui
