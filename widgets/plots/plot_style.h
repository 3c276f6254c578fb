#pragma once
// What the plots of the app share in look, so that a plot of a panel and one of the plot
// panel read alike on a projector, and how a plot's titles, ticks and legend fit its height.

class QCPAxis;
class QCustomPlot;
class QString;

namespace redlab::gui {

/// Width of a curve's pen (px).
inline constexpr double kCurvePenWidth = 2.5;
/// Below this height (px) a plot drops its time axis's title: it would take a third of it.
inline constexpr int kTimeTitleHeight = 160;
/// An axis title shrinks to this point size at the least before it loses its units.
inline constexpr int kSmallestTitlePoints = 9;

/// Sets the axis's title and its fonts: tick labels at `tickPoints`, the title a point larger.
void styleAxis(QCPAxis* axis, const QString& title, int tickPoints);
/// Sets the axis's title as styleAxis() did, to be fitted along the axis (fitPlotToHeight()).
void setAxisTitle(QCPAxis* axis, const QString& title);
/// The title the axis was given (setAxisTitle()), whatever shorter one it shows.
QString axisTitle(const QCPAxis* axis);
/// The title without its units: "dq/dt (m/s, rad/s)" is "dq/dt", "x (m), φ (rad)" is "x, φ".
QString withoutUnits(const QString& title);

/// Fits `plot`'s furniture to a height of `height` px: fewer value ticks on a short plot, the
/// time axis's title only from kTimeTitleHeight, the legend only where all of it shows, and the
/// value axis's title along the axis whole (in a smaller font, or without its units, before it
/// would be cut). Returns whether anything changed.
bool fitPlotToHeight(QCustomPlot* plot, int height);
/// Fits `plot` again after each of its layouts (a resize, a restored dock, an export), with a
/// second replot when the fit changed it.
void keepFittedToHeight(QCustomPlot* plot);

}  // namespace redlab::gui
