#pragma once
/// \file
/// Fitting the window to a lecturer's screen: the window no larger than the screen it opens
/// on, and its docks shared out so that the canvas keeps room on a projector.

class QDockWidget;
class QMainWindow;
class QTabWidget;
class QWidget;

namespace redlab::gui {

/// Shrinks and moves `window` so that it fits the primary screen, its frame included.
void fitToScreen(QMainWindow& window);

/// The parts of the window balanceDocks() shares the room between.
struct DockLayout {
  QDockWidget* sideDock{nullptr};
  QTabWidget* sidePanel{nullptr};  ///< The side dock's tabs
  QDockWidget* plotDock{nullptr};
  QWidget* canvas{nullptr};
};

/// Gives the side panel the width its tabs need (at most 45 % of the window) and the canvas at
/// least half the window's height, shrinking the plots down to their minimum. Docks that are
/// hidden or floating are left alone.
void balanceDocks(QMainWindow& window, const DockLayout& docks);

}  // namespace redlab::gui
