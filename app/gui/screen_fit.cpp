#include "screen_fit.h"

#include <QDockWidget>
#include <QEvent>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QWindow>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace redlab::gui {
namespace {

// A title bar and borders as GNOME, KDE, Xfce and openbox draw them at scale 1 (their title
// bars are 20 to 37 pixels high): enough that the status line is not pushed off the screen
// before the real frame is known, little enough that the gap below is small.
constexpr QMargins kPlausibleFrameDevicePixels(4, 36, 4, 4);
// How often and how long the window is looked at after its first show for the frame the
// window manager put around it (it arrives a few event-loop turns after the map).
constexpr int kFrameCheckMs = 50;
constexpr int kFrameChecks = 60;
// The side panel's tabs shrink to this point size at the least to show without scroll arrows.
constexpr int kSmallestTabPoints = 9;

// The frame around `window`: the window manager's once the window has one, else a plausible one.
QMargins frameOf(const QWidget& window) {
  if (const QWindow* handle = window.windowHandle(); handle && window.isVisible()) {
    const QMargins drawn = handle->frameMargins();
    if (!drawn.isNull())
      return drawn;
  }
  const QScreen* screen = screenOf(window);
  return screen ? plausibleFrame(*screen) : QMargins();
}

// Watches a window from its first show until its frame is known, then fits it once more.
class FrameWatcher : public QObject {
 public:
  explicit FrameWatcher(QWidget& window)
      : QObject(&window), window_(window), fittedSize_(window.size()) {
    window.installEventFilter(this);
    timer_.setInterval(kFrameCheckMs);
    connect(&timer_, &QTimer::timeout, this, &FrameWatcher::check);
  }

  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched != &window_ || event->type() != QEvent::Show || timer_.isActive() || checks_ > 0)
      return false;
    // A size set on purpose since the first fit (a test's projector, a script's) stands: the
    // second fit only corrects the first one's guess at the frame.
    if (window_.size() != fittedSize_)
      window_.removeEventFilter(this);
    else if (framed())
      refit();  // a platform that knows the frame at once (offscreen): before the first paint
    else
      timer_.start();
    return false;
  }

 private:
  bool framed() const {
    const QWindow* handle = window_.windowHandle();
    return handle && !handle->frameMargins().isNull();
  }

  void check() {
    ++checks_;
    // Without a frame by the end there is no window manager to draw one (a kiosk): the fit
    // before the show, with a frame reserved, stands.
    if (framed())
      refit();
    else if (checks_ >= kFrameChecks)
      stop();
  }

  void stop() {
    timer_.stop();
    window_.removeEventFilter(this);
  }

  void refit() {
    stop();
    giveBackTheReserve(window_.windowHandle()->frameMargins());
    fitToScreen(window_);
  }

  // A window as wide or as high as the room the reserved frame left (and not resized since)
  // takes the room a thinner real frame leaves.
  void giveBackTheReserve(const QMargins& drawn) {
    const QScreen* screen = screenOf(window_);
    if (!screen || window_.size() != fittedSize_ || window_.isMaximized() || window_.isFullScreen())
      return;
    const QRect available = screen->availableGeometry();
    const QSize reservedRoom = available.marginsRemoved(plausibleFrame(*screen)).size();
    const QSize drawnRoom = available.marginsRemoved(drawn).size();
    QSize size = window_.size();
    if (size.width() == reservedRoom.width())
      size.setWidth(drawnRoom.width());
    if (size.height() == reservedRoom.height())
      size.setHeight(drawnRoom.height());
    if (size != window_.size())
      window_.resize(size);
  }

  QWidget& window_;
  QTimer timer_;
  int checks_{0};
  QSize fittedSize_;  ///< What the fit before the show made of the window
};

// The tabs in the application's font if they all show in `width` px that way, else a point
// smaller at a time: the tab names are for the lecturer to pick, and on a 1024 px window in
// presentation mode the alternative was scroll arrows with half the tabs out of sight.
void fitTabsToWidth(QTabBar& tabs, int width) {
  QFont font = tabs.font();
  while (tabs.sizeHint().width() > width && font.pointSize() > kSmallestTabPoints) {
    font.setPointSize(font.pointSize() - 1);
    tabs.setFont(font);
  }
}

}  // namespace

QMargins plausibleFrame(const QScreen& screen) {
  const qreal ratio = std::max<qreal>(1.0, screen.devicePixelRatio());
  const QMargins& m = kPlausibleFrameDevicePixels;
  const auto logical = [ratio](int pixels) { return static_cast<int>(std::ceil(pixels / ratio)); };
  return QMargins(logical(m.left()), logical(m.top()), logical(m.right()), logical(m.bottom()));
}

QRect fittedGeometry(const QRect& geometry, const QMargins& frame, const QRect& available) {
  const QRect room = available.marginsRemoved(frame);  // where the contents may go
  const QSize size = geometry.size().boundedTo(room.size());
  // Kept where it is if it fits there, else moved just far enough to be inside.
  const int x =
      std::clamp(geometry.x(), room.left(), std::max(room.left(), room.right() + 1 - size.width()));
  const int y =
      std::clamp(geometry.y(), room.top(), std::max(room.top(), room.bottom() + 1 - size.height()));
  return QRect(QPoint(x, y), size);
}

QScreen* screenOf(const QWidget& window) {
  if (window.isVisible() && window.screen())
    return window.screen();
  // Before the first show the window has not been given a screen yet: a restored geometry
  // says which one it will open on.
  if (QScreen* under = QGuiApplication::screenAt(window.geometry().center()))
    return under;
  return window.screen() ? window.screen() : QGuiApplication::primaryScreen();
}

void fitToScreen(QWidget& window) {
  // A maximized or full-screen window is the window manager's to place.
  if (window.isMaximized() || window.isFullScreen())
    return;
  const QScreen* screen = screenOf(window);
  if (!screen)
    return;
  const QMargins frame = frameOf(window);
  const QRect fitted = fittedGeometry(window.geometry(), frame, screen->availableGeometry());
  if (fitted.size() != window.size())
    window.resize(fitted.size());
  // move() places a window by its frame's corner.
  const QPoint frameCorner = fitted.topLeft() - QPoint(frame.left(), frame.top());
  if (fitted.topLeft() != window.geometry().topLeft())
    window.move(frameCorner);
}

void fitAgainOnceFramed(QWidget& window) {
  new FrameWatcher(window);
}

void balanceDocks(QMainWindow& window, const DockLayout& docks) {
  if (!docks.sidePanel || !docks.sideDock->isVisible() || docks.sideDock->isFloating())
    return;
  // Tabs, plus the frame and the dock's margins around them.
  constexpr int kTabsFrame = 16;
  QTabBar& tabs = *docks.sidePanel->tabBar();
  if (tabs.font().resolve() != 0)
    tabs.setFont(QFont());  // back to the application's font, presentation size or not
  const int tabsWidth = tabs.sizeHint().width() + kTabsFrame;
  // A page that scrolls (the Solver tab) as wide as its fields need, so that it does not scroll
  // sideways with a method's name cut, as long as the canvas keeps half the width.
  int pageWidth = 0;
  if (const auto* page = qobject_cast<const QScrollArea*>(docks.sidePanel->currentWidget());
      page && page->widget() && page->viewport()->width() > 0)
    pageWidth = page->widget()->minimumSizeHint().width() + docks.sideDock->width() -
                page->viewport()->width();
  const int sideWidth =
      std::max({docks.sidePanel->minimumWidth(), std::min(tabsWidth, window.width() * 9 / 20),
                std::min(pageWidth, window.width() / 2)});
  fitTabsToWidth(tabs, sideWidth - kTabsFrame);
  if (std::abs(docks.sideDock->width() - sideWidth) > 2)
    window.resizeDocks({docks.sideDock}, {sideWidth}, Qt::Horizontal);
  if (!docks.plotDock->isVisible() || docks.plotDock->isFloating())
    return;
  // The canvas and the plots share the height between the run controls and the status line:
  // the canvas keeps half the window, the plots may take the rest up to kPlotHeight, and a
  // taller plot a user dragged stays as long as the canvas keeps its half.
  const int plotHeight = docks.plotDock->height();
  const int spare = docks.canvas->height() + plotHeight - window.height() / 2;
  const int wanted = std::max({std::min(plotHeight, spare), std::min(kPlotHeight, spare),
                               docks.plotDock->minimumSizeHint().height()});
  // resizeDocks() sizes the whole bottom area, whose tabs (Plots, Compare) under the dock come
  // on top of the dock's own height.
  const int areaTabs =
      std::max(0, window.statusBar()->y() - docks.plotDock->geometry().bottom() - 1);
  if (std::abs(wanted - plotHeight) > 2)
    window.resizeDocks({docks.plotDock}, {wanted + areaTabs}, Qt::Vertical);
}

}  // namespace redlab::gui
