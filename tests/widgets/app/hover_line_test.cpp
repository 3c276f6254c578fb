// The hover line never covers what it describes: with an obstacle in its usual corner it takes
// another one.
#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QMouseEvent>
#include <QTest>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::WindowTest;

void hoverAt(ArmCanvas& canvas, const QPointF& pixel) {
  QMouseEvent move(QEvent::MouseMove, pixel, canvas.mapToGlobal(pixel.toPoint()), Qt::NoButton,
                   Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(&canvas, &move);
}

TEST_F(WindowTest, TheHoverLineNeverCoversTheObstacleItDescribes) {
  ArmCanvas& canvas = *window_.canvas();
  QLabel* line = canvas.findChild<QLabel*>("hoverLine");
  ASSERT_NE(line, nullptr);
  // An obstacle in each bottom corner and top corner in turn, where the line would sit.
  const double inset = 60.0;
  const QPointF corners[] = {QPointF(canvas.width() - inset, canvas.height() - inset),
                             QPointF(inset, canvas.height() - inset), QPointF(inset, inset),
                             QPointF(canvas.width() - inset, inset)};
  // The legend's corner is the legend's to hover (it takes the press there).
  canvas.setLegendVisible(false);
  for (const QPointF& pixel : corners) {
    while (!document().obstacles().empty())
      ASSERT_TRUE(document().removeObstacle(0).isEmpty());
    const double radius = canvas.view().toWorld(40.0);
    int index = -1;
    ASSERT_TRUE(document().addObstacle(canvas.view().toWorld(pixel), radius, &index).isEmpty());
    canvas.repaint();
    hoverAt(canvas, canvas.obstaclePixel(index));
    ASSERT_TRUE(line->isVisible())
        << "no hover line over obstacle at " << pixel.x() << ", " << pixel.y();
    ASSERT_TRUE(canvas.handleAt(canvas.obstaclePixel(index)).isObstacle());
    const QPointF centre = canvas.obstaclePixel(index);
    const double pixels = canvas.view().toPixels(document().obstacles()[index].radius);
    const QRectF obstacle(centre.x() - pixels, centre.y() - pixels, 2 * pixels, 2 * pixels);
    EXPECT_FALSE(QRectF(line->geometry()).intersects(obstacle))
        << "the line covers the obstacle at " << pixel.x() << ", " << pixel.y();
  }
  canvas.setLegendVisible(true);
}

}  // namespace
}  // namespace redlab::gui
