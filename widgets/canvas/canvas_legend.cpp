#include "canvas/canvas_legend.h"

#include "canvas/canvas_style.h"
#include "canvas/workspace_overlay.h"

namespace redlab::gui {
namespace {

const std::vector<LegendEntry>& modeLegendEntries(RunMode mode) {
  static const std::vector<LegendEntry> live = {
      {style::kVermillion, Qt::SolidLine, "target x^d"},
      {style::kGreen, Qt::SolidLine, "path travelled"},
      {style::kBlack, Qt::DashLine, "planned path x_d(t)"},
      {style::kSkyBlue, Qt::DashLine, "surface of influence"},
      {style::kOrange, Qt::SolidLine, "critical point, avoidance direction"},
      {style::kBuffer, Qt::SolidLine, "limit buffer (red: weight W_0)"},
      {style::kPurple, Qt::SolidLine, "joint rates dq/dt"},
  };
  static const std::vector<LegendEntry> velocity = {
      {style::kBlack, Qt::SolidLine, "desired ẋ (drag its tip)"},
      {style::kGreen, Qt::DashLine, "achieved J_e dq/dt = ẋ + e"},
      {style::kPurple, Qt::SolidLine, "joint rates dq/dt"},
      {style::kBuffer, Qt::SolidLine, "limit buffer (red: weight W_0)"},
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

}  // namespace redlab::gui
