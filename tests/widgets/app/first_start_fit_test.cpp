// The first start fits the screen, the window's frame and title bar included: the fit itself at
// a lecturer's three screens, and the real window on the screen it opens on (offscreen, which
// draws no frame: the frame a window manager draws is measured by first_start_frame.sh).
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <QTest>
#include <QWindow>

#include "main_window.h"
#include "screen_fit.h"

namespace redlab::gui {
namespace {

struct Screen {
  const char* name;
  QRect available;  ///< Logical pixels: a 2560 x 1600 projector at scale 2 is 1280 x 800
  QMargins frame;   ///< A title bar and borders as a desktop might draw them
};

const Screen kScreens[] = {
    {"1280x800", QRect(0, 0, 1280, 800), QMargins(1, 29, 1, 1)},
    {"1024x700", QRect(0, 0, 1024, 700), QMargins(4, 36, 4, 4)},
    // A panel at the top, and the title bar at half its device height.
    {"2560x1600 at scale 2", QRect(0, 14, 1280, 786), QMargins(1, 15, 1, 1)},
};

bool inside(const QRect& outer, const QRect& inner) {
  return outer.contains(inner.topLeft()) && outer.contains(inner.bottomRight());
}

// The window's frame: the one the window manager drew, else a plausible one at the place
// move() puts the frame's corner (pos()), as the window manager will.
QRect frameOf(const QWidget& window, const QScreen& screen) {
  if (window.windowHandle() && !window.windowHandle()->frameMargins().isNull())
    return window.frameGeometry();
  return QRect(window.pos(), window.geometry().marginsAdded(plausibleFrame(screen)).size());
}

// Whether the window's least size fits `available` with a frame around it: the offscreen
// platform's one screen (800 x 600) is smaller than a lecturer's.
bool roomFor(const QWidget& window, const QScreen& screen) {
  const QSize least =
      window.minimumSizeHint().grownBy(plausibleFrame(screen)).expandedTo(window.minimumSize());
  const QSize available = screen.availableGeometry().size();
  return least.width() <= available.width() && least.height() <= available.height();
}

TEST(FittedGeometry, TheFrameFitsAndAWindowThatFitsIsLeftAlone) {
  for (const Screen& screen : kScreens) {
    SCOPED_TRACE(screen.name);
    // The window's wish on a first start, larger than every screen here, at the origin and
    // past the right and bottom edges.
    for (const QPoint& corner : {QPoint(0, 0), QPoint(600, 500), QPoint(-50, -20)}) {
      const QRect wish(corner, QSize(1500, 950));
      const QRect fitted = fittedGeometry(wish, screen.frame, screen.available);
      EXPECT_TRUE(inside(screen.available, fitted.marginsAdded(screen.frame)))
          << "frame " << fitted.marginsAdded(screen.frame).width() << " x "
          << fitted.marginsAdded(screen.frame).height();
      // As large as the screen allows: the frame touches both of its edges.
      EXPECT_EQ(fitted.marginsAdded(screen.frame).height(), screen.available.height());
      EXPECT_EQ(fitted.marginsAdded(screen.frame).width(), screen.available.width());
    }
    const QRect small(screen.available.topLeft() + QPoint(100, 80), QSize(600, 400));
    EXPECT_EQ(fittedGeometry(small, screen.frame, screen.available), small);
  }
}

TEST(PlausibleFrame, ReservesATitleBarOnEveryScreen) {
  for (const QScreen* screen : QGuiApplication::screens()) {
    const QMargins frame = plausibleFrame(*screen);
    EXPECT_GT(frame.top(), frame.bottom()) << "a title bar above";
    EXPECT_GE(frame.top() * screen->devicePixelRatio(), 20.0);
    EXPECT_GE(frame.left(), 0);
  }
}

// A first start: no geometry, no dock layout, no presentation mode saved.
class FirstStart : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings settings;
    settings.remove("window");
    settings.remove("view");
  }
};

TEST_F(FirstStart, TheWindowWithAPlausibleFrameFitsItsScreenBeforeItIsShown) {
  MainWindow window;
  const QScreen* screen = screenOf(window);
  ASSERT_NE(screen, nullptr);
  if (!roomFor(window, *screen))
    GTEST_SKIP() << "this screen is smaller than the window's least size";
  const QRect available = screen->availableGeometry();
  const QRect frame = frameOf(window, *screen);
  EXPECT_TRUE(inside(available, frame))
      << frame.width() << " x " << frame.height() << " at " << frame.x() << ", " << frame.y()
      << " on " << available.width() << " x " << available.height();
}

TEST_F(FirstStart, TheShownWindowsFrameFitsItsScreensAvailableArea) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QScreen* screen = window.screen();
  EXPECT_EQ(screen, screenOf(window));
  if (!roomFor(window, *screen))
    GTEST_SKIP() << "this screen is smaller than the window's least size";
  // Also after the second fit once a window manager has framed it (under Xvfb and openbox).
  QTest::qWait(500);
  const QRect available = screen->availableGeometry();
  const QRect frame = frameOf(window, *screen);
  RecordProperty("frame", QString("%1x%2+%3+%4")
                              .arg(frame.width())
                              .arg(frame.height())
                              .arg(frame.x())
                              .arg(frame.y())
                              .toStdString());
  EXPECT_TRUE(inside(available, frame))
      << frame.width() << " x " << frame.height() << " at " << frame.x() << ", " << frame.y();
}

// A window larger than its screen, as a geometry restored from a larger screen is, shrinks and
// moves inside it with its frame.
TEST_F(FirstStart, AWindowLargerThanItsScreenShrinksInsideIt) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QScreen* screen = window.screen();
  if (!roomFor(window, *screen))
    GTEST_SKIP() << "this screen is smaller than the window's least size";
  const QRect available = screen->availableGeometry();
  window.setGeometry(QRect(available.topLeft() + QPoint(40, 40), available.size() * 2));
  QTest::qWait(50);
  fitToScreen(window);
  QTest::qWait(200);
  const QRect frame = frameOf(window, *screen);
  EXPECT_TRUE(inside(available, frame)) << frame.width() << " x " << frame.height();
}

}  // namespace
}  // namespace redlab::gui
