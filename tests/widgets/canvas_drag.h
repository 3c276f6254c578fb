#pragma once
// A hand's drag on a widget for the widget tests: press, eight mouse moves, release.

#include <QApplication>
#include <QMouseEvent>
#include <QPointF>
#include <QTest>
#include <QWidget>

namespace redlab::gui::test {

/// Presses the left button at `from`, moves in kDragSteps steps to `to` and releases there.
inline void dragOnWidget(QWidget& widget, const QPointF& from, const QPointF& to) {
  constexpr int kDragSteps = 8;
  const QPoint start = from.toPoint();
  const QPoint end = to.toPoint();
  QTest::mousePress(&widget, Qt::LeftButton, Qt::NoModifier, start);
  for (int s = 1; s <= kDragSteps; ++s) {
    const QPoint at = start + (end - start) * s / kDragSteps;
    // QTest::mouseMove sends no button state; a drag needs the left button held.
    QMouseEvent move(QEvent::MouseMove, at, widget.mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(&widget, &move);
  }
  QTest::mouseRelease(&widget, Qt::LeftButton, Qt::NoModifier, end);
}

}  // namespace redlab::gui::test
