#include "main_menus.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QToolButton>
#include <QUndoStack>

#include <algorithm>
#include <utility>

#include "canvas/arm_canvas.h"
#include "canvas/workspace_overlay.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "field_focus.h"
#include "file_actions.h"
#include "help_texts.h"
#include "keyboard_map.h"
#include "main_window.h"
#include "panels/run_controls.h"
#include "panels/solver_panel.h"
#include "presentation_mode.h"
#include "redlab/session/arm_editing.h"
#include "redlab/session/lab_defaults.h"
#include "window_messages.h"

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
  buildEscape();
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
  buildModeActions(*run);
  run->addSeparator();
  run->addAction(
      "Play / pause", this, [&document] { document.setRunning(!document.running()); },
      QKeySequence(Qt::Key_Space));
  // Forward is one live frame in live mode, as the run controls' button; back only moves
  // through a planned run.
  const auto forward = [&document](int steps) {
    if (document.mode() == RunMode::Trajectory) {
      document.stepCursor(steps);
      return;
    }
    for (int k = 0; k < steps; ++k)
      document.step();
  };
  run->addAction(
      "Step forward", this, [forward] { forward(1); }, QKeySequence(Qt::Key_Right));
  run->addAction(
      "Step back", this, [&document] { document.stepCursor(-1); }, QKeySequence(Qt::Key_Left));
  run->addAction(
         QString("Step forward %1 Δt").arg(kLongStep), this, [forward] { forward(kLongStep); },
         QKeySequence(Qt::SHIFT + Qt::Key_Right))
      ->setObjectName("run-forward-long");
  run->addAction(
         QString("Step back %1 Δt").arg(kLongStep), this,
         [&document] { document.stepCursor(-kLongStep); }, QKeySequence(Qt::SHIFT + Qt::Key_Left))
      ->setObjectName("run-back-long");
  run->addAction(
      "Reset", this, [&document] { document.reset(); }, QKeySequence(Qt::Key_Home));
  // Home's opposite; a live run has no end to jump to.
  run->addAction(
         "Jump to the end of the run", this,
         [&document] {
           if (document.mode() == RunMode::Trajectory && document.trajectory())
             document.setCursor(document.trajectory()->size() - 1);
         },
         QKeySequence(Qt::Key_End))
      ->setObjectName("run-end");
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
  run->addSeparator();
  buildMethodActions(*run);
}

void MainMenus::buildModeActions(QMenu& run) {
  SceneDocument& document = window_.document();
  struct ModeEntry {
    RunMode mode;
    const char* text;
    const char* name;
    Qt::Key key;
  };
  auto* modes = new QActionGroup(this);
  for (const ModeEntry& entry :
       {ModeEntry{RunMode::Live, "&Live mode", "run-live", Qt::Key_1},
        ModeEntry{RunMode::Trajectory, "&Trajectory mode", "run-trajectory", Qt::Key_2},
        ModeEntry{RunMode::Rates, "R&ates mode", "run-rates", Qt::Key_3}}) {
    QAction* action = run.addAction(entry.text);
    action->setObjectName(entry.name);
    action->setCheckable(true);
    action->setData(static_cast<int>(entry.mode));
    action->setShortcut(QKeySequence(Qt::CTRL + entry.key));
    modes->addAction(action);
    // The same request as the run controls' button, which names the key in its tool tip.
    connect(action, &QAction::triggered, this,
            [this, &document, mode = entry.mode] { showResult_(document.setMode(mode)); });
    QToolButton* button = window_.runControls()->modeButton(entry.mode);
    button->setToolTip(QString("%1 (%2)").arg(
        button->toolTip(), action->shortcut().toString(QKeySequence::NativeText)));
  }
  // Checked from the document, also after a refused request or a mode set elsewhere.
  const auto showMode = [modes, &document] {
    for (QAction* action : modes->actions())
      action->setChecked(action->data().toInt() == static_cast<int>(document.mode()));
  };
  connect(&document, &SceneDocument::modeChanged, this, showMode);
  for (QAction* action : modes->actions())
    connect(action, &QAction::triggered, this, showMode);
  showMode();
}

void MainMenus::buildMethodActions(QMenu& run) {
  run.addAction(
         "&Next method", this, [this] { stepMethod(+1); },
         QKeySequence(Qt::CTRL + Qt::Key_BracketRight))
      ->setObjectName("run-next-method");
  run.addAction(
         "Pre&vious method", this, [this] { stepMethod(-1); },
         QKeySequence(Qt::CTRL + Qt::Key_BracketLeft))
      ->setObjectName("run-previous-method");
}

void MainMenus::stepMethod(int offset) {
  // The list the solver panel offers, in its order: the keys walk what the menu shows.
  const QComboBox& methods = *window_.solverPanel()->methodBox();
  const int count = methods.count();
  if (count == 0)
    return;
  SceneDocument& document = window_.document();
  const int current = std::max(0, methods.findData(static_cast<int>(document.settings().method)));
  const int next = ((current + offset) % count + count) % count;
  showResult_(document.setMethod(static_cast<Method>(methods.itemData(next).toInt())));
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
  presentation_ = view->addAction("P&resentation (large lines and text, full screen)");
  presentation_->setObjectName("view-presentation");
  presentation_->setCheckable(true);
  presentation_->setShortcut(QKeySequence(Qt::Key_F5));
  presentationMode_ = new PresentationMode(window_, *canvas, *presentation_);
  // A presenter's remote sends Shift+F5 for "start the slides": it only enters, so a second
  // press never leaves the show by surprise (F5 and Esc leave).
  view->addAction(
          "Start presentation", this, [this] { presentation_->setChecked(true); },
          QKeySequence(Qt::SHIFT + Qt::Key_F5))
      ->setObjectName("view-presentation-start");
}

void MainMenus::buildHelpMenu() {
  QMenu* help = window_.menuBar()->addMenu("&Help");
  help->addAction("&How to use", this,
                  [this] { QMessageBox::information(&window_, "Redundancy Lab", howToUseText()); });
  help->addAction("Canvas &key", this, [this] { window_.showCanvasKey(); });
  // Read from the actions when it opens, so that it lists every key the window has then.
  help->addAction("&Keyboard shortcuts", this,
                  [this] {
                    openInformation(window_, "keyboardShortcuts", "Keyboard shortcuts",
                                    keyboardShortcutsText(keyboardMap(window_)));
                  })
      ->setObjectName("help-keyboard");
  help->addSeparator();
  help->addAction("&About Redundancy Lab", this, [this] { window_.showAbout(); });
}

void MainMenus::buildEscape() {
  ArmCanvas* canvas = window_.canvas();
  fieldFocus_ = new FieldFocus(window_, *canvas);
  auto* escape =
      new QAction("Cancel the drawing, else leave the field, else leave presentation", this);
  escape->setObjectName("escape");
  escape->setShortcut(QKeySequence(Qt::Key_Escape));
  window_.addAction(escape);
  // One key, the nearest thing first: the stroke being drawn, then the field being typed in
  // (the canvas gets the keys back), then the slides.
  connect(escape, &QAction::triggered, this, [this, canvas] {
    if (canvas->drawingPath()) {
      canvas->setDrawingPath(false);
      return;
    }
    if (fieldFocus_->leaveField())
      return;
    presentation_->setChecked(false);
  });
}

}  // namespace redlab::gui
