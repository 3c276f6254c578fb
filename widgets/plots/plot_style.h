#pragma once
// What the plots of the app share in look, so that a plot of a panel and one of the plot
// panel read alike on a projector.

class QCPAxis;
class QString;

namespace redlab::gui {

/// Width of a curve's pen (px).
inline constexpr double kCurvePenWidth = 2.5;

/// Sets the axis's label and its fonts: tick labels at `tickPoints`, the label a point larger.
void styleAxis(QCPAxis* axis, const QString& label, int tickPoints);

}  // namespace redlab::gui
