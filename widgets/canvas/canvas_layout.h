#pragma once
/// \file
/// Where the canvas's furniture goes in its viewport: the legend in its corner, the scale bar
/// at the bottom left, an error banner wherever it hides least of the arm. The painter draws
/// there and ArmCanvas hit-tests there, so both ask this one class; it paints nothing and needs
/// no widget (only Qt's value types and the font's metrics).

#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QSizeF>
#include <QString>

#include <vector>

#include "canvas/canvas_legend.h"
#include "canvas/view_transform.h"

namespace redlab::gui {

/// A "nice" spacing near `approx`: 1, 2 or 5 times a power of ten (the grid, the scale bar).
double niceStep(double approx);

/// A length for a label: mm below 1 cm, cm below 1 m, else m, three significant digits.
QString formatLength(double metres);

/// The scale bar's geometry for one view: a bar of `metres` drawn `pixels` long from `start`.
struct ScaleBar {
  double metres{0.0};
  double pixels{0.0};
  QPointF start{};    ///< The bar's left end.
  QRectF labelBox{};  ///< Where its length is written, centred above the bar.
  QRectF box{};       ///< The bar with its label and end ticks: what nothing should cover.
};

class CanvasLayout {
 public:
  /// The gap between the viewport's edges and the legend or the banner.
  static constexpr double kMargin = 10.0;
  /// The height the scale bar keeps free at the bottom left.
  static constexpr double kScaleBarHeight = 56.0;
  /// The banner's padding around its text, and the lines of text beyond which it widens to its
  /// whole span (it then takes the lines it needs, up to the canvas's height).
  static constexpr double kBannerPadding = 10.0;
  static constexpr double kBannerMaxLines = 4.0;

  /// The layout of a viewport of `viewport` pixels whose text is in `font`.
  CanvasLayout(QSize viewport, const QFont& font) : viewport_(viewport), font_(font) {}

  /// The legend box for `entries` in `corner`; at the bottom left it sits above the scale bar.
  QRectF legendRect(const std::vector<LegendEntry>& entries, Qt::Corner corner) const;
  /// The corner a legend dropped at `box` goes to: the quarter of the viewport its centre is in.
  Qt::Corner cornerNearest(const QRectF& box) const;
  /// The scale bar for `view`: about 120 pixels of a nice length, at the bottom left.
  ScaleBar scaleBar(const ViewTransform& view) const;
  /// Where an error banner with `text` goes: at the top or the bottom, across the middle or
  /// beside what it must not cover (`keepOut`: the legend, the scale bar), wherever it hides
  /// least of the `links` (points along them) and of the `marks` (joints, tip, target: each
  /// worth a link's length). Empty when no place is wide enough.
  QRectF bannerRect(const QString& text, const std::vector<QRectF>& keepOut,
                    const std::vector<QPointF>& links, const std::vector<QPointF>& marks) const;
  /// The part of the viewport a fit of a scene `extent` (in any unit) wide and high uses: all
  /// of it, or the strip beside, above or below `legend` where the scene is drawn largest and
  /// clear of it.
  QRectF fitArea(const QRectF& legend, const QSizeF& extent) const;

 private:
  QSize viewport_;
  QFont font_;
};

}  // namespace redlab::gui
