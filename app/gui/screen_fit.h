#pragma once
/// \file
/// Fitting the window to a lecturer's screen: the window, its frame and title bar included, no
/// larger than the screen it is on, and its docks shared out so that the canvas keeps room on a
/// projector and the plots keep theirs.

#include <QMargins>
#include <QRect>

class QDockWidget;
class QMainWindow;
class QScreen;
class QTabWidget;
class QWidget;

namespace redlab::gui {

/// The frame a window manager draws around a window before the window has one to measure: a
/// title bar and thin borders as common desktops draw them (device pixels), in `screen`'s
/// logical pixels.
QMargins plausibleFrame(const QScreen& screen);

/// Where a window whose contents have `geometry` and whose frame is `frame` goes on a screen
/// whose free area is `available`: as large as it was but no larger than fits, frame included,
/// and moved inside if it was not.
QRect fittedGeometry(const QRect& geometry, const QMargins& frame, const QRect& available);

/// The screen `window` is on: the one it was shown on, else the one under its centre (a
/// restored geometry's screen), else the primary one. Null only without any screen.
QScreen* screenOf(const QWidget& window);

/// Shrinks and moves `window` so that it fits the free area of its screen, its frame
/// included: the frame the window manager drew if it is known yet, else plausibleFrame().
void fitToScreen(QWidget& window);

/// Fits `window` again once a window manager has framed it: the frame is known only after the
/// window is mapped, so for a few seconds after the first show the window is looked at until
/// its frame can be measured. Call it after the first fit: a window resized between the two
/// (on purpose) or that gets no frame in that time (no window manager) keeps its size.
void fitAgainOnceFramed(QWidget& window);

/// The parts of the window balanceDocks() shares the room between.
struct DockLayout {
  QDockWidget* sideDock{nullptr};
  QTabWidget* sidePanel{nullptr};  ///< The side dock's tabs
  QDockWidget* plotDock{nullptr};
  QWidget* canvas{nullptr};
};

/// The plots' height where the window has room for it (px).
inline constexpr int kPlotHeight = 240;

/// Gives the side panel the width its tabs need (at most 45 % of the window; where that is too
/// little, the tabs' text shrinks until every tab shows), the canvas at least half the
/// window's height, and the plots what remains up to kPlotHeight: a layout saved on another
/// screen (a 700-line one in presentation mode, restored on a projector) gets the same shares
/// as one made here. Docks that are hidden or floating are left alone.
void balanceDocks(QMainWindow& window, const DockLayout& docks);

}  // namespace redlab::gui
