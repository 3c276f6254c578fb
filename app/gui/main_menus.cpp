#include "main_menus.h"

#include <QAction>
#include <QApplication>
#include <QFont>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QUndoStack>

#include <utility>

#include "canvas/arm_canvas.h"
#include "canvas/workspace_overlay.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "file_actions.h"
#include "help_texts.h"
#include "main_window.h"
#include "redlab/session/arm_editing.h"
#include "redlab/session/lab_defaults.h"

namespace redlab::gui {

MainMenus::MainMenus(MainWindow& window, FileActions& files, ShowResult showResult)
    : QObject(&window), window_(window), files_(files), showResult_(std::move(showResult)) {
  buildFileMenu();
  buildEditMenu();
  window_.menuBar()->addMenu("&Arm")->addAction("&Edit arm…", this,
                                                [this] { window_.showArmEditor(); });
  buildPathMenu();
  buildRunMenu();
  buildViewMenu();
  buildHelpMenu();
}

void MainMenus::buildFileMenu() {
  QMenu* file = window_.menuBar()->addMenu("&File");
  QMenu* fresh = file->addMenu("&New");
  fresh->setObjectName("newSceneMenu");
  for (const ArmPreset& preset : armPresets()) {
    const QString key = QString::fromStdString(preset.key);
    QAction* action = fresh->addAction(QString::fromStdString(preset.title), this,
                                       [this, key] { showResult_(files_.newScene(key)); });
    action->setObjectName("new-" + key);
    if (preset.key == "PRR")
      action->setShortcut(QKeySequence::New);
  }
  file->addAction(
      "&Open scenario…", this, [this] { files_.chooseAndOpen(); }, QKeySequence::Open);
  files_.setRecentMenu(file->addMenu("Open &recent"));
  file->addSeparator();
  file->addAction(
      "&Save", this, [this] { files_.save(); }, QKeySequence::Save);
  file->addAction(
      "Save &as…", this, [this] { files_.chooseAndSave(); },
      QKeySequence(Qt::CTRL + Qt::SHIFT + Qt::Key_S));
  file->addSeparator();
  file->addAction("Export &trajectory as CSV…", this,
                  [this] { files_.chooseAndExportTrajectory(); });
  file->addAction("Export &plot as PNG/PDF…", this, [this] { files_.chooseAndExportPlot(); });
  file->addSeparator();
  // Through close(), not QApplication::quit(): closeEvent() asks about unsaved changes and
  // saves the settings, whichever way the user leaves.
  file->addAction(
      "&Quit", this, [this] { window_.close(); }, QKeySequence::Quit);
}

void MainMenus::buildEditMenu() {
  // Edit sits after File, as in every desktop app.
  QMenu* edit = window_.menuBar()->addMenu("&Edit");
  QUndoStack& stack = window_.undo().stack();
  QAction* undo = stack.createUndoAction(edit, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = stack.createRedoAction(edit, "&Redo");
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL + Qt::SHIFT + Qt::Key_Z), QKeySequence(Qt::CTRL + Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
}

void MainMenus::buildRunMenu() {
  SceneDocument& document = window_.document();
  QMenu* run = window_.menuBar()->addMenu("&Run");
  run->addAction(
      "Play / pause", this, [&document] { document.setRunning(!document.running()); },
      QKeySequence(Qt::Key_Space));
  run->addAction(
      "Step forward", this,
      [&document] {
        if (document.mode() == RunMode::Trajectory)
          document.stepCursor(1);
        else
          document.step();
      },
      QKeySequence(Qt::Key_Right));
  run->addAction(
      "Step back", this, [&document] { document.stepCursor(-1); }, QKeySequence(Qt::Key_Left));
  run->addAction(
      "Reset", this, [&document] { document.reset(); }, QKeySequence(Qt::Key_Home));
  run->addAction("Reset to the &example", this,
                 [this] { showResult_(files_.resetToLoadedScene()); });
  run->addAction(
      "Plan trajectory", this, [this, &document] { showResult_(document.planTrajectory()); },
      QKeySequence(QString::fromLatin1(kPlanShortcut)));
  // Trajectory mode always plans from the scene's start posture; this is the one way to make
  // it the posture the live loop reached instead (undoable, and kept by Save).
  run->addAction("Plan from the &current posture", this,
                 [this, &document] { showResult_(document.planFromCurrentPosture()); })
      ->setObjectName("run-plan-from-current");
}

void MainMenus::buildViewMenu() {
  ArmCanvas* canvas = window_.canvas();
  QMenu* view = window_.menuBar()->addMenu("&View");
  view->addAction("&Fit to scene", canvas, &ArmCanvas::fitToScene, QKeySequence(Qt::Key_F));
  view->addMenu(canvas->legendMenu());
  QAction* pose = view->addAction("&Pose mode (drag links)");
  pose->setCheckable(true);
  pose->setShortcut(QKeySequence(Qt::Key_P));
  connect(pose, &QAction::toggled, canvas, &ArmCanvas::setPoseMode);
  QAction* rates = view->addAction("Show joint &rates");
  rates->setCheckable(true);
  rates->setChecked(true);
  connect(rates, &QAction::toggled, canvas, &ArmCanvas::setShowRates);
  QAction* ellipse = view->addAction("&Manipulability ellipse");
  ellipse->setCheckable(true);
  ellipse->setShortcut(QKeySequence(Qt::Key_M));
  connect(ellipse, &QAction::toggled, canvas, &ArmCanvas::setShowManipulability);
  QAction* nullSpace = view->addAction("&Null-space direction");
  nullSpace->setCheckable(true);
  nullSpace->setShortcut(QKeySequence(Qt::Key_N));
  connect(nullSpace, &QAction::toggled, canvas, &ArmCanvas::setShowNullSpace);
  QAction* workspace = view->addAction("&Workspace (reachable area)");
  workspace->setObjectName("viewWorkspace");
  workspace->setCheckable(true);
  workspace->setShortcut(QKeySequence(Qt::Key_W));
  QAction* singular = view->addAction(
      QString("&Singularities (σ_min of J_e < %1 m)").arg(WorkspaceOverlay::kSingularityThreshold));
  singular->setObjectName("viewSingularities");
  singular->setCheckable(true);
  singular->setShortcut(QKeySequence(Qt::Key_S));
  const auto showShading = [canvas, workspace, singular] {
    canvas->setShowWorkspace(workspace->isChecked(), singular->isChecked());
  };
  connect(workspace, &QAction::toggled, this, showShading);
  connect(singular, &QAction::toggled, this, showShading);
  presentation_ = view->addAction("P&resentation (large lines and text)");
  presentation_->setCheckable(true);
  presentation_->setShortcut(QKeySequence(Qt::Key_F5));
  // Switching presentation off brings back the font the desktop gave the app, which need not
  // be 10 pt (the tests' offscreen platform gives 12 pt): a fixed size would leave the panels
  // smaller or larger than they were before F5.
  const QFont normalFont = QApplication::font();
  connect(presentation_, &QAction::toggled, this, [canvas, normalFont](bool on) {
    canvas->setPresentation(on);
    QFont font = normalFont;
    if (on)
      font.setPointSizeF(15.0);
    QApplication::setFont(font);
  });
}

void MainMenus::buildHelpMenu() {
  QMenu* help = window_.menuBar()->addMenu("&Help");
  help->addAction("&How to use", this,
                  [this] { QMessageBox::information(&window_, "Redundancy Lab", howToUseText()); });
  help->addAction("Canvas &key", this, [this] { window_.showCanvasKey(); });
  help->addSeparator();
  help->addAction("&About Redundancy Lab", this, [this] { window_.showAbout(); });
}

}  // namespace redlab::gui
