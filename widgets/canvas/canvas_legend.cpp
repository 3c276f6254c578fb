#include "canvas/canvas_legend.h"

#include <QFontInfo>
#include <QFontMetricsF>

#include <algorithm>

#include "canvas/canvas_style.h"
#include "canvas/workspace_overlay.h"

namespace redlab::gui {
namespace {

const std::vector<LegendEntry>& modeLegendEntries(RunMode mode) {
  static const std::vector<LegendEntry> live = {
      {style::kVermillion, Qt::SolidLine, "target x^d", Qt::NoBrush, "target"},
      {style::kGreen, Qt::SolidLine, "path travelled", Qt::NoBrush, "path"},
      {style::kBlack, Qt::DashLine, "planned path x_d(t)", Qt::NoBrush, "x_d(t)"},
      {style::kSkyBlue, Qt::DashLine, "surface of influence", Qt::NoBrush, "influence"},
      {style::kOrange, Qt::SolidLine, "critical point, avoidance direction", Qt::NoBrush,
       "critical point"},
      {style::kBuffer, Qt::SolidLine, "limit buffer (red: weight W_0)", Qt::NoBrush,
       "limit buffer"},
      {style::kPurple, Qt::SolidLine, "joint rates dq/dt", Qt::NoBrush, "dq/dt"},
  };
  static const std::vector<LegendEntry> velocity = {
      {style::kBlack, Qt::SolidLine, "desired ẋ (drag its tip)", Qt::NoBrush, "desired ẋ"},
      {style::kGreen, Qt::DashLine, "achieved J_e dq/dt = ẋ + e", Qt::NoBrush, "achieved"},
      {style::kPurple, Qt::SolidLine, "joint rates dq/dt", Qt::NoBrush, "dq/dt"},
      {style::kBuffer, Qt::SolidLine, "limit buffer (red: weight W_0)", Qt::NoBrush,
       "limit buffer"},
  };
  return mode == RunMode::Rates ? velocity : live;
}

}  // namespace

std::vector<LegendEntry> legendEntries(RunMode mode, const WorkspaceOverlay* workspace) {
  std::vector<LegendEntry> entries = modeLegendEntries(mode);
  if (workspace)
    for (const WorkspaceLegendRow& row : workspace->legendRows())
      entries.push_back({style::kBlack, Qt::SolidLine, row.text, row.swatch});
  return entries;
}

QSizeF legendSize(const std::vector<LegendEntry>& rows, const QFont& font) {
  using M = LegendMetrics;
  const QFontMetricsF metrics(font);
  double widest = 0;
  for (const LegendEntry& row : rows)
    widest = std::max(widest, metrics.horizontalAdvance(row.text));
  return QSizeF(
      M::kTextLeft + widest + M::kTextRight,
      (metrics.height() + M::kRowGap) * static_cast<double>(rows.size()) + 2 * M::kPadding);
}

FittedLegend fitLegend(const std::vector<LegendEntry>& entries, const QFont& font, QSize viewport) {
  const double room = kLegendAreaShare * viewport.width() * viewport.height();
  std::vector<LegendEntry> brief = entries;
  for (LegendEntry& row : brief)
    if (!row.brief.isEmpty())
      row.text = row.brief;
  const auto fits = [room](const QSizeF& size) { return size.width() * size.height() <= room; };
  if (const QSizeF size = legendSize(entries, font); fits(size))
    return {entries, font, size};
  // The brief texts first, at the canvas's size; then smaller, a pixel at a time.
  QFont smaller = font;
  for (int pixels = QFontInfo(font).pixelSize(); pixels > kSmallestLegendPixels; --pixels) {
    smaller.setPixelSize(pixels);
    if (const QSizeF size = legendSize(brief, smaller); fits(size))
      return {brief, smaller, size};
  }
  // A canvas smaller than a projector's: the smallest legend rather than none, which would
  // leave the colours unexplained.
  smaller.setPixelSize(std::min(QFontInfo(font).pixelSize(), kSmallestLegendPixels));
  return {brief, smaller, legendSize(brief, smaller)};
}

}  // namespace redlab::gui
