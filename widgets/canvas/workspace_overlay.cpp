#include "canvas/workspace_overlay.h"

#include <QFontMetricsF>
#include <QPen>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <utility>

#include "canvas/canvas_layout.h"
#include "canvas/canvas_style.h"
#include "document/scene_document.h"

namespace redlab::gui {
namespace {

QColor withAlpha(QColor colour, int alpha) {
  colour.setAlpha(alpha);
  return colour;
}

// The reachable fill: light enough that the grid, the paths and the arm read through it, dark
// enough to see on a projector's washed-out white.
const QColor kReachableFill = withAlpha(style::kSkyBlue, 72);
// The singular hatch: stripes of this period and width (pixels) over a tint. The tint is
// strong enough on its own for a band a cell or two wide (a stretched arm's rim), where few
// stripes fall, to read as a continuous line.
constexpr int kHatchPeriod = 10;
constexpr int kHatchWidth = 3;
const QColor kHatchStripe = withAlpha(style::kVermillion, 230);
const QColor kHatchTint = withAlpha(style::kVermillion, 110);
// The computing note sits this far right of the scale bar.
constexpr double kNoteGap = 12.0;
constexpr double kNotePadding = 5.0;

// One tile of the hatch: diagonal stripes ("/") that join across tiles.
const QImage& hatchTile() {
  static const QImage tile = [] {
    QImage image(kHatchPeriod, kHatchPeriod, QImage::Format_ARGB32_Premultiplied);
    for (int y = 0; y < kHatchPeriod; ++y)
      for (int x = 0; x < kHatchPeriod; ++x)
        image.setPixel(
            x, y,
            qPremultiply(
                ((x + y) % kHatchPeriod < kHatchWidth ? kHatchStripe : kHatchTint).rgba()));
    return image;
  }();
  return tile;
}

// A raster of the map as an image, a cell a pixel, the map's top row (largest y) first: `on`
// where the raster is 1, transparent elsewhere.
QImage rasterImage(const WorkspaceMap& map, const std::vector<std::uint8_t>& raster,
                   const QColor& on) {
  QImage image(map.cells, map.cells, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  const QRgb pixel = qPremultiply(on.rgba());
  for (int row = 0; row < map.cells; ++row) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(map.cells - 1 - row));
    for (int column = 0; column < map.cells; ++column)
      if (raster[static_cast<std::size_t>(map.index(column, row))])
        line[column] = pixel;
  }
  return image;
}

// The limits the map sweeps a joint over (absent ones as infinite: the core treats them alike).
std::pair<double, double> sweptLimits(const Joint& joint) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!joint.limits)
    return {-kInf, kInf};
  return {joint.limits->lower, joint.limits->upper};
}

// A prismatic joint with a side unlimited: the map takes the core's unlimited slide there.
bool hasFreeSlide(const ArmModel& arm) {
  return std::any_of(arm.joints.begin(), arm.joints.end(), [](const Joint& joint) {
    const auto [lower, upper] = sweptLimits(joint);
    return joint.type == JointType::Prismatic && !(std::isfinite(lower) && std::isfinite(upper));
  });
}

}  // namespace

/// What the worker hands back: the map with its images, or why there is none.
struct WorkspaceOverlay::Result {
  WorkspaceMap map;
  QImage reachable;
  QImage singular;
  QString problem;
};

struct WorkspaceOverlay::Worker {
  Key key;
  std::atomic<bool> cancel{false};
  std::thread thread;
};

bool WorkspaceOverlay::Key::operator==(const Key& other) const {
  if (cells != other.cells || arm.joints.size() != other.arm.joints.size())
    return false;
  // The buffers and the name do not change the map.
  for (std::size_t j = 0; j < arm.joints.size(); ++j) {
    const Joint& a = arm.joints[j];
    const Joint& b = other.arm.joints[j];
    if (a.type != b.type || a.length != b.length || sweptLimits(a) != sweptLimits(b))
      return false;
  }
  return true;
}

WorkspaceOverlay::WorkspaceOverlay(const SceneDocument& document, QObject* parent)
    : QObject(parent), document_(document) {
  connect(&document_, &SceneDocument::sceneChanged, this, &WorkspaceOverlay::refresh);
}

WorkspaceOverlay::~WorkspaceOverlay() {
  if (!worker_)
    return;
  worker_->cancel.store(true);
  worker_->thread.join();
  // The worker's queued call, if it was posted, dies with this object's posted events.
}

void WorkspaceOverlay::setShown(bool reachable, bool singular) {
  if (reachable == showReachable_ && singular == showSingular_)
    return;
  showReachable_ = reachable;
  showSingular_ = singular;
  refresh();
  emit changed();
}

int WorkspaceOverlay::cellsFor(const QSize& size) {
  const int longest = std::max(size.width(), size.height());
  // A 7R map takes about 0.13 s of CPU at 256 cells and 0.55 s at 512 (quadratic in the
  // cells): the finer grids only where the canvas is large enough to show them.
  if (longest < 1000)
    return 256;
  return longest < 1500 ? 384 : 512;
}

void WorkspaceOverlay::setCanvasSize(const QSize& size) {
  const int cells = cellsFor(size);
  if (cells == cells_)
    return;
  cells_ = cells;
  refresh();
}

bool WorkspaceOverlay::computing() const {
  // A cancelled computation with nothing queued behind it brings no map.
  return worker_ && (nextKey_ || !worker_->cancel.load());
}

WorkspaceOverlay::Key WorkspaceOverlay::currentKey() const {
  return Key{document_.model(), cells_};
}

void WorkspaceOverlay::refresh() {
  if (!shown())
    return;
  Key key = currentKey();
  if (mapKey_ && *mapKey_ == key) {
    // Back to the kept arm (an undo during a computation): what runs is for another one.
    if (nextKey_)
      ++dropped_;
    nextKey_.reset();
    if (worker_ && !worker_->cancel.exchange(true))
      emit changed();  // the note goes: nothing is awaited any more
    return;
  }
  if (!worker_) {
    startWorker(std::move(key));
    emit changed();
    return;
  }
  const bool inFlightIsCurrent = !nextKey_ && !worker_->cancel.load() && worker_->key == key;
  if (inFlightIsCurrent || (nextKey_ && *nextKey_ == key))
    return;
  // One computation at a time: the one in flight is for an older arm.
  worker_->cancel.store(true);
  if (nextKey_)
    ++dropped_;
  nextKey_ = std::move(key);
}

void WorkspaceOverlay::startWorker(Key key) {
  worker_ = std::make_unique<Worker>();
  worker_->key = std::move(key);
  Worker* worker = worker_.get();
  WorkspaceMapOptions options;
  options.cells = worker->key.cells;
  options.singularityThreshold = kSingularityThreshold;
  worker->thread = std::thread([this, worker, arm = worker->key.arm, options] {
    auto result = std::make_shared<Result>();
    try {
      result->map = computeWorkspaceMap(arm, options, &worker->cancel);
      if (result->map.complete) {
        result->reachable = rasterImage(result->map, result->map.reachable, kReachableFill);
        result->singular = rasterImage(result->map, result->map.singular, Qt::black);
      }
    } catch (const std::exception& error) {
      result->problem = QString("workspace: %1").arg(error.what());
    }
    QMetaObject::invokeMethod(
        this, [this, result] { workerFinished(result); }, Qt::QueuedConnection);
  });
}

void WorkspaceOverlay::workerFinished(std::shared_ptr<Result> result) {
  worker_->thread.join();
  const bool cancelled = worker_->cancel.load();
  Key key = std::move(worker_->key);
  worker_.reset();
  if (cancelled || (!result->map.complete && result->problem.isEmpty())) {
    ++dropped_;
  } else {
    mapKey_ = std::move(key);
    map_ = std::move(result->map);
    reachableImage_ = std::move(result->reachable);
    singularMask_ = std::move(result->singular);
    problem_ = std::move(result->problem);
    ++installed_;
  }
  if (nextKey_) {
    Key next = std::move(*nextKey_);
    nextKey_.reset();
    startWorker(std::move(next));
  }
  emit changed();
}

QImage WorkspaceOverlay::shadingLayer(const QRectF& square, const QRect& visible) const {
  if (visible.isEmpty())
    return {};
  QImage image(visible.size(), QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter layer(&image);
  layer.translate(-visible.topLeft());
  if (showSingular_) {
    // The hatch is laid in screen pixels (stripes the same width at any zoom): the singular
    // cells are drawn as a mask, and the hatch kept where the mask is.
    layer.drawImage(square, singularMask_);
    layer.setCompositionMode(QPainter::CompositionMode_SourceIn);
    layer.fillRect(visible, QBrush(hatchTile()));
  }
  if (showReachable_) {
    // Under the hatch, smoothed: the disc's edge is not a staircase of cells.
    layer.setCompositionMode(QPainter::CompositionMode_DestinationOver);
    layer.setRenderHint(QPainter::SmoothPixmapTransform, true);
    layer.drawImage(square, reachableImage_);
  }
  return image;
}

void WorkspaceOverlay::paint(QPainter& painter, const ViewTransform& view,
                             const QSize& size) const {
  if (!shown())
    return;
  if (!reachableImage_.isNull()) {
    const double side = map_.cellSize * map_.cells;
    const QPointF topLeft = view.toPixels(map_.origin + Eigen::Vector2d(0.0, side));
    const QRectF square(topLeft, QSizeF(view.toPixels(side), view.toPixels(side)));
    const QRect visible = square.toAlignedRect().intersected(QRect(QPoint(0, 0), size));
    const int layers = (showReachable_ ? 1 : 0) | (showSingular_ ? 2 : 0);
    // A live run repaints every frame with the same view: the scaled shading is kept, and
    // drawn again only after a pan, a zoom, a new map or a toggle.
    if (layerStamp_ != installed_ || layerMapRect_ != square || layerVisible_ != visible ||
        layerKinds_ != layers) {
      layerStamp_ = installed_;
      layerMapRect_ = square;
      layerVisible_ = visible;
      layerKinds_ = layers;
      layer_ = shadingLayer(square, visible);
    }
    if (!layer_.isNull())
      painter.drawImage(visible.topLeft(), layer_);
  }
  const QString note =
      problem_.isEmpty() ? (computing() ? QString(kComputingNote) : QString()) : problem_;
  if (note.isEmpty())
    return;
  const QFontMetricsF metrics(painter.font());
  const QRectF bar = CanvasLayout(size, painter.font()).scaleBar(view).box;
  const QSizeF box(metrics.horizontalAdvance(note) + 2 * kNotePadding,
                   metrics.height() + 2 * kNotePadding);
  const QRectF rect(QPointF(bar.right() + kNoteGap, bar.center().y() - 0.5 * box.height()), box);
  painter.save();
  painter.setPen(QPen(QColor(200, 200, 200), 1.0));
  painter.setBrush(QColor(255, 255, 255, 225));
  painter.drawRoundedRect(rect, 4, 4);
  painter.setPen(style::kBlack);
  painter.drawText(rect, Qt::AlignCenter, note);
  painter.restore();
}

std::vector<WorkspaceLegendRow> WorkspaceOverlay::legendRows() const {
  std::vector<WorkspaceLegendRow> rows;
  if (showReachable_) {
    QString text = "reachable workspace (joint limits)";
    if (hasFreeSlide(document_.model()))
      text = QString("reachable workspace (free slides ±%1 m)")
                 .arg(WorkspaceMapOptions{}.unlimitedSlide, 0, 'g', 3);
    rows.push_back({QBrush(kReachableFill), text});
  }
  if (showSingular_)
    rows.push_back(
        {QBrush(hatchTile()),
         QString("near-singular: σ_min(J_e) < %1 m").arg(kSingularityThreshold, 0, 'g', 3)});
  return rows;
}

QString WorkspaceOverlay::describe(const Eigen::Vector2d& p) const {
  if (!shown() || !map_.complete)
    return {};
  const int cell = map_.cellAt(p);
  const bool reachable = cell >= 0 && map_.reachable[static_cast<std::size_t>(cell)];
  if (showSingular_ && reachable && map_.singular[static_cast<std::size_t>(cell)])
    return QString("near-singular: some posture reaching it has σ_min(J_e) < %1 m")
        .arg(kSingularityThreshold, 0, 'g', 3);
  if (!showReachable_)
    return {};
  return reachable ? QString("reachable within the limits") : QString("out of reach");
}

}  // namespace redlab::gui
