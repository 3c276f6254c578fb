#include "canvas/canvas_layout.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace redlab::gui {
namespace {

// What hiding a joint, the tip or the target costs a banner's place, against a point of a link.
constexpr double kBannerMarkCost = 8.0;
// A banner is never squeezed narrower than this beside something it must not cover.
constexpr double kBannerNarrowest = 240.0;
// The scale bar: this many pixels long, roughly, from this far in from the bottom left.
constexpr double kScaleBarPixels = 120.0;
constexpr double kScaleBarLeft = 20.0;
constexpr double kScaleBarBottom = 24.0;
// A fit leaves this many pixels between the scene's rectangle and the legend.
constexpr double kLegendGap = 8.0;
// A strip beside the legend narrower than this is no place for the scene.
constexpr double kSmallestFitArea = 60.0;

}  // namespace

double niceStep(double approx) {
  const double power = std::pow(10.0, std::floor(std::log10(approx)));
  for (double factor : {1.0, 2.0, 5.0, 10.0})
    if (factor * power >= approx)
      return factor * power;
  return 10.0 * power;
}

QString formatLength(double metres) {
  if (metres < 0.01)
    return QString("%1 mm").arg(metres * 1e3, 0, 'g', 3);
  if (metres < 1.0)
    return QString("%1 cm").arg(metres * 1e2, 0, 'g', 3);
  return QString("%1 m").arg(metres, 0, 'g', 3);
}

QRectF CanvasLayout::legendRect(const std::vector<LegendEntry>& entries, Qt::Corner corner) const {
  // Briefer and smaller on a small canvas (canvas_legend.h).
  const QSizeF size = fitLegend(entries, font_, viewport_).size;
  const bool left = corner == Qt::TopLeftCorner || corner == Qt::BottomLeftCorner;
  const bool top = corner == Qt::TopLeftCorner || corner == Qt::TopRightCorner;
  const double x = left ? kMargin : viewport_.width() - size.width() - kMargin;
  // At the bottom left the scale bar has the corner: the legend sits above it.
  const double bottom = viewport_.height() - kMargin - (left ? kScaleBarHeight : 0.0);
  const double y = top ? kMargin : bottom - size.height();
  return QRectF(QPointF(x, y), size);
}

Qt::Corner CanvasLayout::cornerNearest(const QRectF& box) const {
  const QPointF centre = box.center();
  const bool left = centre.x() < 0.5 * viewport_.width();
  const bool top = centre.y() < 0.5 * viewport_.height();
  return top ? (left ? Qt::TopLeftCorner : Qt::TopRightCorner)
             : (left ? Qt::BottomLeftCorner : Qt::BottomRightCorner);
}

ScaleBar CanvasLayout::scaleBar(const ViewTransform& view) const {
  ScaleBar bar;
  bar.metres = niceStep(view.toWorld(kScaleBarPixels));
  bar.pixels = view.toPixels(bar.metres);
  bar.start = QPointF(kScaleBarLeft, viewport_.height() - kScaleBarBottom);
  bar.labelBox = QRectF(bar.start.x(), bar.start.y() - 28, bar.pixels, 20);
  bar.box = QRectF(kScaleBarLeft - 6, viewport_.height() - 52, bar.pixels + 12, 36);
  return bar;
}

QRectF CanvasLayout::bannerRect(const QString& text, const std::vector<QRectF>& keepOut,
                                const std::vector<QPointF>& links,
                                const std::vector<QPointF>& marks) const {
  const QFontMetricsF metrics(font_);
  const double w = viewport_.width();
  // The box of `text` wrapped within the span [left, right], centred in it, at the top or the
  // bottom of the viewport.
  const auto boxIn = [&](double left, double right, bool top) {
    const auto wrapped = [&](double width) {
      return metrics.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap | Qt::AlignLeft, text);
    };
    const double span = std::max(120.0, right - left - 2 * kBannerPadding);
    QRectF textBox = wrapped(std::min(span, 0.7 * w - 2 * kBannerPadding));
    // A long message on a small canvas (a 1024 px projector in presentation mode) takes the
    // whole span rather than more lines, and as many lines as the canvas has rather than be cut.
    if (textBox.height() > kBannerMaxLines * metrics.lineSpacing())
      textBox = wrapped(span);
    const double tallest = viewport_.height() - 2 * kMargin - 2 * kBannerPadding;
    const double height = std::min(textBox.height(), tallest) + 2 * kBannerPadding;
    const double width = textBox.width() + 2 * kBannerPadding;
    const double y = top ? kMargin : viewport_.height() - kMargin - height;
    return QRectF(0.5 * (left + right - width), y, width, height);
  };
  // The whole width, and the room either side of each thing the banner must not cover.
  std::vector<std::pair<double, double>> spans = {{kMargin, w - kMargin}};
  for (const QRectF& out : keepOut) {
    spans.emplace_back(kMargin, out.left() - kMargin);
    spans.emplace_back(out.right() + kMargin, w - kMargin);
  }
  // The first place that covers nothing it must not and hides least of the arm, the tip and
  // the target (a mark counts as much as a length of link); the top comes first.
  QRectF best;
  double bestCost = std::numeric_limits<double>::infinity();
  for (bool top : {true, false}) {
    for (const auto& [left, right] : spans) {
      if (right - left < kBannerNarrowest)
        continue;
      const QRectF box = boxIn(left, right, top);
      double cost = 0.0;
      for (const QRectF& out : keepOut)
        if (box.intersects(out))
          cost += 1000.0;
      const QRectF reach =
          box.adjusted(-kBannerPadding, -kBannerPadding, kBannerPadding, kBannerPadding);
      for (const QPointF& point : links)
        if (reach.contains(point))
          cost += 1.0;
      for (const QPointF& point : marks)
        if (reach.contains(point))
          cost += kBannerMarkCost;
      if (cost < bestCost) {
        bestCost = cost;
        best = box;
      }
    }
  }
  return best;
}

QRectF CanvasLayout::fitArea(const QRectF& legend, const QSizeF& extent) const {
  const QRectF full(0.0, 0.0, viewport_.width(), viewport_.height());
  if (legend.isEmpty() || extent.width() <= 0.0 || extent.height() <= 0.0)
    return full;
  // The scene's rectangle as a fit into `area` draws it (centred, the smaller scale).
  const auto scaleIn = [&](const QRectF& area) {
    return std::min(area.width() / extent.width(), area.height() / extent.height());
  };
  const auto drawnIn = [&](const QRectF& area) {
    const double scale = scaleIn(area);
    const QSizeF size(scale * extent.width(), scale * extent.height());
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

}  // namespace redlab::gui
