// CanvasLayout without a widget: where the legend, the scale bar and the banner go in a
// viewport, and the part of it a fit uses beside the legend. The painter draws there and the
// canvas hit-tests there, so these are the places both agree on.
#include <gtest/gtest.h>

#include <QFont>
#include <QFontMetricsF>

#include <cmath>
#include <vector>

#include "canvas/canvas_layout.h"
#include "canvas/canvas_legend.h"
#include "canvas/view_transform.h"

namespace redlab::gui {
namespace {

const QSize kViewport(900, 600);

QFont layoutFont() {
  QFont font;
  font.setPixelSize(13);
  return font;
}

ViewTransform viewOf(double pixelsPerMetre) {
  ViewTransform view;
  // A world square of 1 m fitted into that many pixels.
  view.fit(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0),
           QSizeF(pixelsPerMetre, pixelsPerMetre));
  return view;
}

TEST(CanvasLayoutTest, LegendSitsInEachCornerInsideTheViewport) {
  const CanvasLayout layout(kViewport, layoutFont());
  const std::vector<LegendEntry> entries = legendEntries(RunMode::Live);
  const QRectF viewport(QPointF(0, 0), QSizeF(kViewport));
  const double m = CanvasLayout::kMargin;
  const QRectF topLeft = layout.legendRect(entries, Qt::TopLeftCorner);
  const QRectF topRight = layout.legendRect(entries, Qt::TopRightCorner);
  const QRectF bottomLeft = layout.legendRect(entries, Qt::BottomLeftCorner);
  const QRectF bottomRight = layout.legendRect(entries, Qt::BottomRightCorner);
  for (const QRectF& box : {topLeft, topRight, bottomLeft, bottomRight}) {
    EXPECT_TRUE(viewport.contains(box));
    EXPECT_EQ(box.size(), topLeft.size()) << "the corner moves the legend, not its size";
  }
  EXPECT_DOUBLE_EQ(topLeft.left(), m);
  EXPECT_DOUBLE_EQ(topLeft.top(), m);
  EXPECT_DOUBLE_EQ(topRight.right(), kViewport.width() - m);
  EXPECT_DOUBLE_EQ(bottomRight.bottom(), kViewport.height() - m);
  // At the bottom left the scale bar keeps its corner.
  EXPECT_DOUBLE_EQ(bottomLeft.bottom(), kViewport.height() - m - CanvasLayout::kScaleBarHeight);
}

TEST(CanvasLayoutTest, LegendGrowsARowPerEntryAndFitsTheWidestText) {
  const CanvasLayout layout(kViewport, layoutFont());
  std::vector<LegendEntry> entries = legendEntries(RunMode::Rates);
  const QRectF before = layout.legendRect(entries, Qt::TopRightCorner);
  entries.push_back({Qt::black, Qt::SolidLine, "a much longer row than any of the others here"});
  const QRectF after = layout.legendRect(entries, Qt::TopRightCorner);
  const QFontMetricsF metrics(layoutFont());
  EXPECT_NEAR(after.height() - before.height(), metrics.height() + 4, 1e-9);
  EXPECT_GT(after.width(), metrics.horizontalAdvance(entries.back().text));
  EXPECT_GT(after.width(), before.width());
}

TEST(CanvasLayoutTest, ADroppedLegendGoesToTheQuarterItsCentreIsIn) {
  const CanvasLayout layout(kViewport, layoutFont());
  const QSizeF size(200, 100);
  EXPECT_EQ(layout.cornerNearest(QRectF(QPointF(10, 10), size)), Qt::TopLeftCorner);
  EXPECT_EQ(layout.cornerNearest(QRectF(QPointF(600, 40), size)), Qt::TopRightCorner);
  EXPECT_EQ(layout.cornerNearest(QRectF(QPointF(30, 400), size)), Qt::BottomLeftCorner);
  EXPECT_EQ(layout.cornerNearest(QRectF(QPointF(500, 300), size)), Qt::BottomRightCorner);
}

TEST(CanvasLayoutTest, ScaleBarIsANiceLengthOfAboutAHundredPixels) {
  const CanvasLayout layout(kViewport, layoutFont());
  for (double scale : {37.0, 250.0, 800.0, 4321.0}) {
    const ScaleBar bar = layout.scaleBar(viewOf(scale));
    const double mantissa = bar.metres / std::pow(10.0, std::floor(std::log10(bar.metres)));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << bar.metres;
    EXPECT_GE(bar.pixels, 120.0 - 1e-9);
    EXPECT_LE(bar.pixels, 2.5 * 120.0);
    EXPECT_NEAR(bar.pixels, scale * bar.metres, 1e-9);
    // Bottom left, its label above it, all inside the box nothing may cover.
    EXPECT_LT(bar.box.left(), bar.start.x());
    EXPECT_LE(bar.box.bottom(), kViewport.height());
    EXPECT_TRUE(bar.box.contains(bar.labelBox.center()));
    EXPECT_LT(bar.labelBox.bottom(), bar.start.y());
  }
  EXPECT_EQ(formatLength(0.005), "5 mm");
  EXPECT_EQ(formatLength(0.2), "20 cm");
  EXPECT_EQ(formatLength(2.0), "2 m");
}

TEST(CanvasLayoutTest, BannerKeepsOutOfTheLegendAndAvoidsTheArm) {
  const CanvasLayout layout(kViewport, layoutFont());
  const QString text = "Refused: the target is out of reach";
  // Nothing in the way: at the top, across the middle.
  const QRectF free = layout.bannerRect(text, {}, {}, {});
  EXPECT_DOUBLE_EQ(free.top(), CanvasLayout::kMargin);
  EXPECT_NEAR(free.center().x(), 0.5 * kViewport.width(), 1e-9);
  // An arm across the top pushes it to the bottom.
  std::vector<QPointF> links;
  for (int x = 0; x <= kViewport.width(); x += 20)
    links.emplace_back(x, 30);
  const QRectF below = layout.bannerRect(text, {}, links, {});
  EXPECT_DOUBLE_EQ(below.bottom(), kViewport.height() - CanvasLayout::kMargin);
  // A legend across the top middle: beside it, not over it.
  const QRectF legend(300, 0, 300, 200);
  const QRectF beside = layout.bannerRect(text, {legend}, {}, {});
  EXPECT_FALSE(beside.isEmpty());
  EXPECT_FALSE(beside.intersects(legend));
}

TEST(CanvasLayoutTest, FitUsesTheStripBesideTheLegendWhereTheSceneIsLargest) {
  const CanvasLayout layout(kViewport, layoutFont());
  const QRectF full(QPointF(0, 0), QSizeF(kViewport));
  EXPECT_EQ(layout.fitArea(QRectF(), QSizeF(1, 1)), full) << "no legend: all of it";
  // A tall legend at the right: a square scene goes left of it, clear of it.
  const QRectF legend(700, 10, 190, 580);
  const QRectF area = layout.fitArea(legend, QSizeF(1, 1));
  EXPECT_LT(area.right(), legend.left());
  EXPECT_DOUBLE_EQ(area.height(), kViewport.height());
}

}  // namespace
}  // namespace redlab::gui
