#include "canvas/arm_canvas.h"

#include <QAction>
#include <QActionGroup>
#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QInputDialog>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QVariantAnimation>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <memory>

#include "canvas/canvas_handles.h"
#include "canvas/canvas_painter.h"
#include "canvas/workspace_overlay.h"
#include "controls/number_list.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/path_simplification.h"

namespace redlab::gui {
namespace {
// The wheel over empty canvas zooms by this per notch.
constexpr double kZoomStep = 1.15;
// A fit leaves this many pixels between the scene's rectangle and the legend.
constexpr double kLegendGap = 8.0;
// A strip beside the legend narrower than this is no place for the scene.
constexpr double kSmallestFitArea = 60.0;
// A drawn stroke ending this close (pixels) to the path's start x_1 is closed onto it.
constexpr double kCloseStrokePixels = 12.0;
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
  view_.fit(low - margin, high + margin, fitArea(high - low + 2.0 * margin));
  fitted_ = true;
  viewIsFit_ = true;
  update();
}

QRectF ArmCanvas::fitArea(const Eigen::Vector2d& extent) const {
  const QRectF full(0.0, 0.0, width(), height());
  const QRectF legend = legendRect();
  if (legend.isEmpty() || extent.x() <= 0.0 || extent.y() <= 0.0)
    return full;
  // The scene's rectangle as a fit into `area` draws it (centred, the smaller scale).
  const auto scaleIn = [&](const QRectF& area) {
    return std::min(area.width() / extent.x(), area.height() / extent.y());
  };
  const auto drawnIn = [&](const QRectF& area) {
    const double scale = scaleIn(area);
    const QSizeF size(scale * extent.x(), scale * extent.y());
    return QRectF(area.center() - QPointF(0.5 * size.width(), 0.5 * size.height()), size);
  };
  const QRectF candidates[] = {
      full,
      QRectF(QPointF(0.0, 0.0), QPointF(legend.left() - kLegendGap, full.bottom())),
      QRectF(QPointF(legend.right() + kLegendGap, 0.0), full.bottomRight()),
      QRectF(QPointF(0.0, 0.0), QPointF(full.right(), legend.top() - kLegendGap)),
      QRectF(QPointF(0.0, legend.bottom() + kLegendGap), full.bottomRight()),
  };
  QRectF best = full;
  double bestScale = -1.0;
  for (const QRectF& area : candidates) {
    if (area.width() < kSmallestFitArea || area.height() < kSmallestFitArea)
      continue;
    if (drawnIn(area).intersects(legend.adjusted(-kLegendGap, -kLegendGap, kLegendGap, kLegendGap)))
      continue;
    if (scaleIn(area) > bestScale) {
      bestScale = scaleIn(area);
      best = area;
    }
  }
  return best;
}

QFont ArmCanvas::canvasFont() const {
  return CanvasPainter::canvasFont(font(), style::sizes(presentation_));
}

QRectF ArmCanvas::legendRect() const {
  if (!overlays_.legend)
    return {};
  const QRectF box = CanvasPainter::legendRect(document_.mode(), canvasFont(), size(),
                                               overlays_.legendCorner, workspace_);
  return draggingLegend_ ? QRectF(legendTopLeft_, box.size()) : box;
}

void ArmCanvas::setLegendVisible(bool on) {
  const bool changed = overlays_.legend != on;
  overlays_.legend = on;
  if (legendAction_->isChecked() != on)
    legendAction_->setChecked(on);
  if (changed && viewIsFit_)
    fitToScene();
  update();
}

void ArmCanvas::setLegendCorner(Qt::Corner corner) {
  const bool changed = overlays_.legendCorner != corner;
  overlays_.legendCorner = corner;
  for (const auto& [where, action] : cornerActions_)
    if (where == corner && !action->isChecked())
      action->setChecked(true);
  if (changed && viewIsFit_)
    fitToScene();
  update();
}

void ArmCanvas::buildLegendMenu() {
  legendMenu_ = new QMenu("&Legend", this);
  legendAction_ = legendMenu_->addAction("Show &legend");
  legendAction_->setCheckable(true);
  legendAction_->setChecked(overlays_.legend);
  legendAction_->setShortcut(QKeySequence(Qt::Key_L));
  // Also the canvas's own action: the key works wherever the View menu is not.
  addAction(legendAction_);
  connect(legendAction_, &QAction::toggled, this, &ArmCanvas::setLegendVisible);
  legendMenu_->addSeparator();
  auto* corners = new QActionGroup(legendMenu_);
  const std::pair<Qt::Corner, const char*> places[] = {{Qt::TopLeftCorner, "Top &left"},
                                                       {Qt::TopRightCorner, "Top &right"},
                                                       {Qt::BottomLeftCorner, "&Bottom left"},
                                                       {Qt::BottomRightCorner, "Bottom ri&ght"}};
  for (const auto& [corner, text] : places) {
    QAction* action = legendMenu_->addAction(text);
    action->setCheckable(true);
    action->setChecked(corner == overlays_.legendCorner);
    corners->addAction(action);
    const Qt::Corner where = corner;
    connect(action, &QAction::triggered, this, [this, where] { setLegendCorner(where); });
    cornerActions_.emplace_back(corner, action);
  }
}

QRectF ArmCanvas::bannerRect() const {
  if (bannerText_.isEmpty())
    return {};
  // What the banner should not hide: points along the links; the joints, the tip and the
  // target (or the x-dot arrow) most of all.
  const Eigen::Matrix2Xd points = framePoints(document_.model(), document_.posture());
  std::vector<QPointF> links;
  std::vector<QPointF> marks;
  constexpr int kPerLink = 8;
  for (int k = 0; k < points.cols(); ++k) {
    marks.push_back(view_.toPixels(points.col(k)));
    for (int s = 1; s < kPerLink && k + 1 < points.cols(); ++s)
      links.push_back(view_.toPixels(points.col(k) + (points.col(k + 1) - points.col(k)) *
                                                         (static_cast<double>(s) / kPerLink)));
  }
  marks.push_back(document_.mode() == RunMode::Rates ? taskRatePixel() : targetPixel());
  std::vector<QRectF> keepOut = {CanvasPainter::scaleBarRect(view_, size())};
  if (overlays_.legend)
    keepOut.push_back(legendRect());
  return CanvasPainter::bannerRect(bannerText_, canvasFont(), size(), keepOut, links, marks);
}

void ArmCanvas::setBannerTimes(int holdMs, int fadeMs) {
  bannerHoldMs_ = std::max(0, holdMs);
  bannerFadeMs_ = std::max(1, fadeMs);
}

void ArmCanvas::showBanner(const QString& text) {
  bannerFade_->stop();
  bannerText_ = text;
  bannerOpacity_ = text.isEmpty() ? 0.0 : 1.0;
  update();
  if (text.isEmpty())
    return;
  const int total = bannerHoldMs_ + bannerFadeMs_;
  bannerFade_->setDuration(total);
  bannerFade_->setKeyValues(
      {{0.0, 1.0}, {static_cast<double>(bannerHoldMs_) / total, 1.0}, {1.0, 0.0}});
  bannerFade_->start();
}

void ArmCanvas::showStatusError() {
  if (!document_.statusIsError()) {
    lastStatusError_.clear();
    return;
  }
  const QString text = document_.statusMessage();
  // Said once: the first frame after a load repeats the load's message without its first line.
  const bool alreadySaid = !lastStatusError_.isEmpty() && lastStatusError_.contains(text);
  lastStatusError_ = text;
  if (!alreadySaid)
    showBanner(text);
}

void ArmCanvas::refreshHover() {
  if (dragged_ || panning_ || draggingLegend_)
    return;
  if (!underMouse()) {
    hovered_ = {};
    emit hoverTextChanged(QString());
    return;
  }
  const std::unique_ptr<DragHandle> handle = pickAt(lastMouse_);
  hovered_ = handle ? handle->id() : CanvasHandle{};
  setCursor(handle ? Qt::PointingHandCursor : idleCursor());
  emit hoverTextChanged(hoverText(handle.get(), lastMouse_));
}

void ArmCanvas::leaveEvent(QEvent* event) {
  // The line described where the pointer was on the canvas; off the canvas it says nothing.
  if (!dragged_ && !panning_ && !draggingLegend_) {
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
  if (drawingPath_)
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
  if (drawingPath_ == on)
    return;
  drawingPath_ = on;
  stroke_.clear();
  setCursor(idleCursor());
  if (on)
    emit hoverTextChanged("Draw a path: press and drag from near the end-effector; Esc: cancel");
  update();
  emit drawingPathChanged(on);
}

void ArmCanvas::finishStroke() {
  std::vector<Eigen::Vector2d> stroke = std::move(stroke_);
  stroke_.clear();
  setDrawingPath(false);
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

void ArmCanvas::paintEvent(QPaintEvent*) {
  QElapsedTimer clock;
  clock.start();
  if (!fitted_)
    fitToScene();
  QPainter painter(this);
  CanvasPainter layers(painter, view_, document_, style::sizes(presentation_), size(), &pathCache_);
  CanvasOverlays shown = overlays_;
  shown.legend = overlays_.legend && !draggingLegend_;
  layers.drawAll(hovered_, shown);
  if (overlays_.legend && draggingLegend_)
    layers.drawLegendIn(legendRect(), workspace_);
  if (!stroke_.empty())
    layers.drawStroke(stroke_);
  if (!bannerText_.isEmpty())
    layers.drawBanner(bannerRect(), bannerText_, bannerOpacity_);
  jointLabels_ = layers.placedLabels();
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
  if (drawingPath_) {
    stroke_ = {view_.toWorld(event->localPos())};
    return;
  }
  if (legendRect().contains(event->localPos())) {
    // The legend is carried to another corner; where it is dropped decides which.
    legendTopLeft_ = legendRect().topLeft();
    legendGrip_ = event->localPos() - legendTopLeft_;
    draggingLegend_ = true;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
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
  if (drawingPath_) {
    // A point per two pixels of travel: enough for the thinning, few for a long stroke.
    if (!stroke_.empty() && view_.toPixels((view_.toWorld(pixel) - stroke_.back()).norm()) >= 2.0) {
      stroke_.push_back(view_.toWorld(pixel));
      update();
    }
    return;
  }
  if (draggingLegend_) {
    legendTopLeft_ = pixel - legendGrip_;
    update();
    return;
  }
  if (panning_) {
    view_.pan(pixel - lastMouse_);
    viewIsFit_ = false;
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
  QString text = hoverText(handle.get(), pixel);
  if (legendRect().contains(pixel))
    text += "  |  legend: drag it to another corner; L hides it";
  emit hoverTextChanged(text);
}

void ArmCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (drawingPath_) {
    if (event->button() == Qt::LeftButton && !stroke_.empty()) {
      stroke_.push_back(view_.toWorld(event->localPos()));
      finishStroke();
    }
    return;
  }
  if (draggingLegend_) {
    const QPointF centre = legendRect().center();
    draggingLegend_ = false;
    const bool left = centre.x() < 0.5 * width();
    const bool top = centre.y() < 0.5 * height();
    setLegendCorner(top ? (left ? Qt::TopLeftCorner : Qt::TopRightCorner)
                        : (left ? Qt::BottomLeftCorner : Qt::BottomRightCorner));
    setCursor(idleCursor());
    lastMouse_ = event->localPos();
    refreshHover();
    return;
  }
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
  viewIsFit_ = false;
  update();
}

void ArmCanvas::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && drawingPath_) {
    setDrawingPath(false);
    return;
  }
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
        showBanner("Obstacle velocity refused: " + parsed.problem);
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
  menu.addMenu(legendMenu_);
  menu.exec(event->globalPos());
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
