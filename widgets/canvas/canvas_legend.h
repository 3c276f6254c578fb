#pragma once
/// \file
/// The legend's tables: which line, dash and colour stand for what in each run mode, and the
/// workspace shading's swatches when it shows; and the legend's fit to a canvas, so that on a
/// small canvas in presentation mode it does not hide the scene. The painter draws it,
/// CanvasLayout places it.

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QSize>
#include <QSizeF>
#include <QString>

#include <vector>

#include "redlab/session/session_types.h"

namespace redlab::gui {

class WorkspaceOverlay;

/// One row of the legend: a line sample (or a filled swatch) and its text.
struct LegendEntry {
  QColor colour{};
  Qt::PenStyle style{Qt::SolidLine};
  QString text{};
  QBrush swatch{Qt::NoBrush};  ///< A filled box instead of the line (an area's shading)
  QString brief{};             ///< A shorter text for a small canvas (empty: the text)
};

/// The rows of `mode` (rates mode shows x-dot and what was achieved, the others the paths),
/// then the rows of `workspace` when given.
std::vector<LegendEntry> legendEntries(RunMode mode, const WorkspaceOverlay* workspace = nullptr);

/// The legend's metrics (px): the padding around its rows, the line sample's span and where
/// the text starts, and the gap between rows.
struct LegendMetrics {
  static constexpr double kPadding = 5.0;
  static constexpr double kSampleLeft = 8.0;
  static constexpr double kSampleRight = 32.0;
  static constexpr double kTextLeft = 38.0;
  static constexpr double kTextRight = 8.0;
  static constexpr double kRowGap = 4.0;
};

/// The largest share of the canvas's area the legend may cover.
inline constexpr double kLegendAreaShare = 0.15;
/// The smallest text the legend shrinks to (px).
inline constexpr int kSmallestLegendPixels = 10;

/// The legend as it is drawn: its rows (with the text they show), the font and the size.
struct FittedLegend {
  std::vector<LegendEntry> rows{};
  QFont font{};
  QSizeF size{};
};

/// The size of a legend of `rows` written in `font`.
QSizeF legendSize(const std::vector<LegendEntry>& rows, const QFont& font);

/// The legend of `entries` on a canvas of `viewport` px whose text is `font`: as written, else
/// with the brief texts, else in a smaller font, the first that covers at most
/// kLegendAreaShare of the canvas (the smallest, at kSmallestLegendPixels, where none does).
FittedLegend fitLegend(const std::vector<LegendEntry>& entries, const QFont& font, QSize viewport);

}  // namespace redlab::gui
