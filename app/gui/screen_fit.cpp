#include "screen_fit.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QTabBar>
#include <QTabWidget>

#include <algorithm>
#include <cstdlib>

namespace redlab::gui {

void fitToScreen(QMainWindow& window) {
  const QScreen* screen = QGuiApplication::primaryScreen();
  if (!screen)
    return;
  const QRect available = screen->availableGeometry();
  // The frame (title bar, borders) comes on top of the widget's size.
  const QSize room = available.size() - (window.frameGeometry().size() - window.geometry().size());
  if (window.width() > room.width() || window.height() > room.height())
    window.resize(std::min(window.width(), room.width()), std::min(window.height(), room.height()));
  if (!available.contains(window.frameGeometry()))
    window.move(available.topLeft());
}

void balanceDocks(QMainWindow& window, const DockLayout& docks) {
  if (!docks.sidePanel || !docks.sideDock->isVisible() || docks.sideDock->isFloating())
    return;
  // Tabs, plus the frame and the dock's margins around them.
  const int tabsWidth = docks.sidePanel->tabBar()->sizeHint().width() + 16;
  const int sideWidth =
      std::max(docks.sidePanel->minimumWidth(), std::min(tabsWidth, window.width() * 9 / 20));
  if (std::abs(docks.sideDock->width() - sideWidth) > 2)
    window.resizeDocks({docks.sideDock}, {sideWidth}, Qt::Horizontal);
  if (!docks.plotDock->isVisible() || docks.plotDock->isFloating())
    return;
  const int want = window.height() / 2;
  const int missing = want - docks.canvas->height();
  if (missing > 0)
    window.resizeDocks(
        {docks.plotDock},
        {std::max(docks.plotDock->minimumSizeHint().height(), docks.plotDock->height() - missing)},
        Qt::Vertical);
}

}  // namespace redlab::gui
