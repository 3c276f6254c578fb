#pragma once
/// \file
/// The legend's tables: which line, dash and colour stand for what in each run mode, and the
/// workspace shading's swatches when it shows. The painter draws them, CanvasLayout sizes them.

#include <QBrush>
#include <QColor>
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
};

/// The rows of `mode` (rates mode shows x-dot and what was achieved, the others the paths),
/// then the rows of `workspace` when given.
std::vector<LegendEntry> legendEntries(RunMode mode, const WorkspaceOverlay* workspace = nullptr);

}  // namespace redlab::gui
