#pragma once
// The whole main window, shown, with its loop stopped: the tests that drive the window step
// the session themselves, frame by frame, as the timer would.

#include <gtest/gtest.h>

#include <QTest>

#include "document/scene_document.h"
#include "main_window.h"

namespace redlab::gui::test {

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Outside presentation (full screen, large text), which an earlier test in the same run
    // may have left in the settings.
    window_.setPresentation(false);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    document().setRunning(false);
  }
  SceneDocument& document() { return window_.document(); }

  MainWindow window_;
};

}  // namespace redlab::gui::test
