// Files, undo and settings of the whole window: save and open, Open Recent, the CSV and plot
// exports, undo and redo of drags and panel edits, and what is remembered between runs.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QUndoStack>

#include <memory>
#include <string>

#include "canvas/arm_canvas.h"
#include "canvas_drag.h"
#include "document/recent_files.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/solver_panel.h"
#include "plots/plot_panel.h"
#include "redlab/motion/trajectory_csv.h"
#include "redlab/scenario/scenario.h"

namespace redlab::gui {
namespace {

// Every MainWindow reads and writes QSettings. This environment is linked into the whole
// widget_tests binary, so no test (in this file or another) touches the user's own settings:
// each test process gets a fresh, empty settings directory.
class IsolatedSettings : public ::testing::Environment {
 public:
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);
    directory_ = std::make_unique<QTemporaryDir>();
    ASSERT_TRUE(directory_->isValid());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, directory_->path() + "/user");
    QSettings::setPath(QSettings::IniFormat, QSettings::SystemScope,
                       directory_->path() + "/system");
  }
  void TearDown() override { directory_.reset(); }

 private:
  std::unique_ptr<QTemporaryDir> directory_;
};

[[maybe_unused]] ::testing::Environment* const kIsolatedSettings =
    ::testing::AddGlobalTestEnvironment(new IsolatedSettings);

QStringList readLines(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
    return {};
  QStringList lines;
  QTextStream in(&file);
  while (!in.atEnd())
    lines.append(in.readLine());
  return lines;
}

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(files_.isValid());
    // Other suites open files too: each test here starts with no recent files.
    QSettings().remove(RecentFiles::kSettingsKey);
    window_ = std::make_unique<MainWindow>();
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    // The tests advance the loop themselves; a running loop would move the arm between checks.
    document().setRunning(false);
  }
  void TearDown() override {
    for (QMessageBox* box : window_->findChildren<QMessageBox*>())
      box->close();
  }

  SceneDocument& document() { return window_->document(); }
  ArmCanvas& canvas() { return *window_->canvas(); }
  QUndoStack& undoStack() { return window_->undo().stack(); }
  QString file(const QString& name) const { return files_.filePath(name); }
  // The open (non-blocking) message box the window shows about a file, or null.
  QMessageBox* fileProblem() const {
    for (QMessageBox* box : window_->findChildren<QMessageBox*>("fileProblem"))
      if (box->isVisible())
        return box;
    return nullptr;
  }
  QAction* editAction(int row) const {
    for (QAction* menu : window_->menuBar()->actions())
      if (menu->text() == "&Edit")
        return menu->menu()->actions().value(row);
    return nullptr;
  }
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(FilesTest, SaveThenOpenReproducesTheScene) {
  ASSERT_TRUE(document().moveObstacle(0, {0.55, 0.35}).isEmpty());
  ASSERT_TRUE(document().setMethod(Method::DampedLeastSquares).isEmpty());
  ASSERT_TRUE(document().setTarget({0.8, 0.45}).isEmpty());
  for (int k = 0; k < 20; ++k)
    document().step();  // a live posture that is not the file's initial posture
  const std::string saved = toJson(document().currentScenario());
  // Save writes the scene's start posture, not where the live loop took the arm.
  const Eigen::VectorXd start = document().session().startPosture();
  ASSERT_NE(document().posture(), start);
  EXPECT_EQ(document().currentScenario().plan.initialPosture, start);

  const QString path = file("scene.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  EXPECT_EQ(window_->currentFile(), path);
  EXPECT_TRUE(undoStack().isClean());

  // Another scene in between, then File > Open of the saved one.
  window_->openScenario(":/scenarios/example-2.9.json");
  ASSERT_NE(toJson(document().currentScenario()), saved);
  window_->openScenario(path);
  EXPECT_EQ(toJson(document().currentScenario()), saved);
  EXPECT_EQ(document().mode(), RunMode::Trajectory) << "it opens on its run, at t = 0";
  EXPECT_EQ(document().posture(), start);
  EXPECT_EQ(document().settings().method, Method::DampedLeastSquares);
  EXPECT_EQ(window_->recentFiles().value(0), path);
}

TEST_F(FilesTest, AFailedSaveNamesThePathAndKeepsTheScene) {
  const std::string before = toJson(document().currentScenario());
  const QString path = file("no-such-folder/scene.json");
  EXPECT_FALSE(window_->saveScenarioAs(path));
  QMessageBox* box = fileProblem();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains(path)) << box->text().toStdString();
  EXPECT_EQ(toJson(document().currentScenario()), before);
  EXPECT_TRUE(window_->currentFile().isEmpty());
}

TEST_F(FilesTest, OneObstacleDragIsOneUndoStep) {
  const Eigen::Vector2d before = document().obstacles().at(0).centre;
  const QPointF grab = canvas().obstaclePixel(0);
  ASSERT_EQ(canvas().handleAt(grab).kind, CanvasHandle::Kind::ObstacleBody);
  const int steps = undoStack().count();
  test::dragOnWidget(canvas(), grab, grab + QPointF(60, -40));  // 8 mouse moves
  const Eigen::Vector2d after = document().obstacles().at(0).centre;
  ASSERT_GT((after - before).norm(), 20.0 / canvas().view().scale());
  ASSERT_EQ(undoStack().count(), steps + 1);
  EXPECT_EQ(undoStack().undoText(), "Move obstacle");

  // Edit > Undo, then Edit > Redo, as the menu triggers them.
  QAction* undo = editAction(0);
  QAction* redo = editAction(1);
  ASSERT_NE(undo, nullptr);
  ASSERT_NE(redo, nullptr);
  EXPECT_EQ(undo->text(), "&Undo Move obstacle");
  undo->trigger();
  EXPECT_EQ(document().obstacles().at(0).centre, before);
  EXPECT_EQ(undoStack().count(), steps + 1);  // restoring recorded nothing
  redo->trigger();
  EXPECT_EQ(document().obstacles().at(0).centre, after);
  EXPECT_EQ(undoStack().count(), steps + 1);
}

TEST_F(FilesTest, UndoOfAMethodChangeRestoresTheMethod) {
  const Method before = document().settings().method;
  ASSERT_NE(before, Method::DampedLeastSquares);
  QComboBox* methods = window_->solverPanel()->methodBox();
  const int dls = methods->findData(static_cast<int>(Method::DampedLeastSquares));
  methods->setFocus();
  // Walk the list with the keyboard, as a user would (the panel reacts to user choices only).
  while (methods->currentIndex() != dls)
    QTest::keyClick(methods, methods->currentIndex() < dls ? Qt::Key_Down : Qt::Key_Up);
  ASSERT_EQ(document().settings().method, Method::DampedLeastSquares);
  EXPECT_EQ(undoStack().undoText(), "Change method");
  undoStack().undo();
  EXPECT_EQ(document().settings().method, before);
  EXPECT_EQ(methods->currentData().toInt(), static_cast<int>(before));
  undoStack().redo();
  EXPECT_EQ(document().settings().method, Method::DampedLeastSquares);
}

TEST_F(FilesTest, UndoOfAnOpenBringsTheSceneBack) {
  const std::string before = toJson(document().currentScenario());
  window_->openScenario(":/scenarios/example-2.9.json");
  ASSERT_EQ(document().scenario().name, "example-2.9");
  EXPECT_EQ(undoStack().undoText(), "Open scene");
  undoStack().undo();
  EXPECT_EQ(toJson(document().currentScenario()), before);
}

TEST_F(FilesTest, TrajectoryCsvHasAHeaderAndOneRowPerStep) {
  const QString path = file("run.csv");
  EXPECT_FALSE(window_->exportTrajectory(path));  // nothing planned yet
  ASSERT_NE(fileProblem(), nullptr);
  fileProblem()->close();

  constexpr int kIntervals = 50;
  const TrajectoryPlan& plan = document().scenario().plan;
  ASSERT_TRUE(
      document().setPlan(plan.period, kIntervals, plan.deceleration, plan.integrator).isEmpty());
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_EQ(document().trajectory()->size(), kIntervals + 1);
  ASSERT_TRUE(window_->exportTrajectory(path));

  const QStringList lines = readLines(path);
  ASSERT_EQ(lines.size(), 1 + kIntervals + 1);
  std::string header;
  for (const std::string& name :
       trajectoryCsvHeader(document().model(), document().scenario().problem.space))
    header += (header.empty() ? "" : ",") + name;
  EXPECT_EQ(lines.front().toStdString(), header);
  EXPECT_TRUE(lines.at(1).startsWith("0,")) << lines.at(1).toStdString();
}

TEST_F(FilesTest, PlotExportWritesTheFrontPlot) {
  for (int k = 0; k < 30; ++k)
    document().step();
  window_->plotPanel()->showPlot(PlotKind::Velocity);
  const QString png = file("plot.png");
  ASSERT_TRUE(window_->exportCurrentPlot(png));
  EXPECT_GT(QFileInfo(png).size(), 0);
  const QImage image(png);
  EXPECT_FALSE(image.isNull());
  const QString pdf = file("plot.pdf");
  ASSERT_TRUE(window_->exportCurrentPlot(pdf));
  EXPECT_GT(QFileInfo(pdf).size(), 0);
}

TEST_F(FilesTest, ADeletedRecentFileIsDropped) {
  const QString first = file("first.json");
  const QString second = file("second.json");
  ASSERT_TRUE(window_->saveScenarioAs(first));
  ASSERT_TRUE(window_->saveScenarioAs(second));
  ASSERT_EQ(window_->recentFiles(), QStringList({second, first}));

  // Chosen from the menu after it was deleted: a message, and the entry is gone.
  ASSERT_TRUE(QFile::remove(first));
  EXPECT_FALSE(window_->openRecentFile(first));
  QMessageBox* box = fileProblem();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains(first)) << box->text().toStdString();
  EXPECT_EQ(window_->recentFiles(), QStringList({second}));

  // Deleted while the app runs: the next look at the menu drops it.
  ASSERT_TRUE(QFile::remove(second));
  QMenu* recent = nullptr;
  for (QMenu* menu : window_->findChildren<QMenu*>())
    if (menu->title() == "Open &recent")
      recent = menu;
  ASSERT_NE(recent, nullptr);
  emit recent->aboutToShow();
  EXPECT_TRUE(window_->recentFiles().isEmpty());
  EXPECT_TRUE(recent->actions().isEmpty());
}

TEST_F(FilesTest, RecentFilesAndPresentationAreRememberedBetweenRuns) {
  const QString path = file("kept.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  window_->setPresentation(true);
  window_->close();  // the settings are written when the window closes

  MainWindow next;
  EXPECT_EQ(next.recentFiles(), QStringList({path}));
  EXPECT_TRUE(QSettings().value("view/presentation").toBool());
  next.setPresentation(false);  // the application font is global: leave it as it was
  window_->setPresentation(false);
}

TEST(SceneUndoNames, EachStepIsNamedByItsEdit) {
  SceneDocument document;
  SceneUndo undo(document);
  ASSERT_TRUE(document.setObstacleRadius(0, 0.2).isEmpty());
  EXPECT_EQ(undo.stack().undoText(), "Resize obstacle");
  ASSERT_TRUE(document.setTarget({0.3, 0.9}).isEmpty());
  EXPECT_EQ(undo.stack().undoText(), "Move target");
  ASSERT_TRUE(document.setTaskEnabled(SceneTask::JointLimits, false).isEmpty());
  EXPECT_EQ(undo.stack().undoText(), "Switch task");
  EXPECT_EQ(undo.stack().count(), 3);
  // An edit that changes nothing (a value typed again) makes no step.
  ASSERT_TRUE(document.setObstacleRadius(0, 0.2).isEmpty());
  EXPECT_EQ(undo.stack().count(), 3);
  undo.stack().undo();
  EXPECT_TRUE(document.taskEnabled(SceneTask::JointLimits));
  EXPECT_EQ(undo.stack().undoText(), "Move target");
}

}  // namespace
}  // namespace redlab::gui
