// GoogleTest main for the widget tests: a QApplication on Qt's offscreen platform, so the
// tests drive real widgets without a display (CI has none).
#include <gtest/gtest.h>

#include <QApplication>

#include <cstdlib>

int main(int argc, char** argv) {
  // Respect an explicit choice (e.g. xcb under Xvfb to watch a test), else run headless.
  if (std::getenv("QT_QPA_PLATFORM") == nullptr)
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  Q_INIT_RESOURCE(scenarios);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
