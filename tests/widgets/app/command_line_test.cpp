// What redundancy-lab does with a scenario argument it cannot open: the window opens anyway,
// with the default scene and a message naming the problem, the way main() builds it (a window,
// openScenario(), then showCommandLineProblem() after show()). The --help and bad-option cases,
// which must work without a display, are CTests of the program itself (CMakeLists.txt).
#include <gtest/gtest.h>

#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTest>

#include "document/scene_document.h"
#include "main_window.h"

namespace redlab::gui {
namespace {

// Opens `path` as main() does for a file argument and shows what went wrong; returns the box.
QMessageBox* openLikeMain(MainWindow& window, const QString& path, QString& problem) {
  problem = window.openScenario(path);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window) || problem.isEmpty())
    return nullptr;
  return window.showCommandLineProblem(problem);
}

TEST(CommandLine, AnUnreadableScenarioOpensTheWindowWithTheDefaultSceneAndTheMessage) {
  QTemporaryDir directory;
  ASSERT_TRUE(directory.isValid());
  const QString path = directory.filePath("broken.json");
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("{\"version\": 1, \"arm\": ");  // cut off mid-document
  file.close();

  MainWindow window;
  window.document().setRunning(false);
  QString problem;
  QMessageBox* box = openLikeMain(window, path, problem);
  ASSERT_NE(box, nullptr) << "the file was accepted: " << problem.toStdString();
  EXPECT_TRUE(problem.contains("broken.json")) << problem.toStdString();
  EXPECT_EQ(window.document().scenario().name, SceneDocument::defaultScenario().name);
  EXPECT_TRUE(window.isVisible());
  EXPECT_TRUE(box->isVisible());
  EXPECT_EQ(box->objectName(), "commandLineProblem");
  EXPECT_TRUE(box->informativeText().contains(problem.toHtmlEscaped()) ||
              box->informativeText().contains(problem));
  box->close();
}

TEST(CommandLine, AMissingFileIsNotCalledABuiltInScenario) {
  MainWindow window;
  window.document().setRunning(false);
  QString problem;
  QMessageBox* box = openLikeMain(window, "/no/such/folder/lesson.json", problem);
  ASSERT_NE(box, nullptr);
  EXPECT_FALSE(problem.contains("built-in")) << problem.toStdString();
  EXPECT_TRUE(problem.contains("lesson.json")) << problem.toStdString();
  EXPECT_EQ(window.document().scenario().name, SceneDocument::defaultScenario().name);
  EXPECT_TRUE(box->isVisible());
  box->close();
}

}  // namespace
}  // namespace redlab::gui
