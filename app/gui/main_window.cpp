#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "canvas/arm_canvas.h"
#include "canvas/workspace_overlay.h"
#include "controls/compact_tab_style.h"
#include "controls/status_label.h"
#include "document/recent_files.h"
#include "document/scene_document.h"
#include "document/scene_files.h"
#include "document/scene_undo.h"
#include "help_texts.h"
#include "panels/arm_editor_panel.h"
#include "panels/compare_panel.h"
#include "panels/example_browser.h"
#include "panels/matrix_inspector.h"
#include "panels/run_controls.h"
#include "panels/self_motion_panel.h"
#include "panels/solver_panel.h"
#include "panels/status_readout.h"
#include "panels/svd_panel.h"
#include "plots/plot_panel.h"
#include "redlab/session/arm_editing.h"

namespace redlab::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Redundancy Lab");
  document_ = new SceneDocument(this);
  canvas_ = new ArmCanvas(*document_);
  runControls_ = new RunControls(*document_);

  auto* centre = new QWidget;
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(runControls_);
  layout->addWidget(canvas_, 1);
  setCentralWidget(centre);

  solverPanel_ = new SolverPanel(*document_);
  examples_ = new ExampleBrowser;
  auto* side = new QTabWidget;
  side->setObjectName("sidePanel");
  // The panel is taller than a projector's 768 lines once every task shows its fields: let it
  // scroll rather than push the window past the screen.
  auto* solverScroll = new QScrollArea;
  solverScroll->setWidget(solverPanel_);
  solverScroll->setWidgetResizable(true);
  solverScroll->setFrameShape(QFrame::NoFrame);
  side->addTab(solverScroll, "Solver");
  side->addTab(examples_, "Examples");
  // No fixed minimum: on a 1024 px screen the panel scrolls sideways rather than pushing the
  // window past the screen; balanceDocks() gives it the width its tabs need where there is room.
  side->setMinimumWidth(240);
  // Six tabs fit a 1280 px screen without scroll arrows only with a narrower padding than the
  // style's (a style sheet would do it too, but it stops the presentation font from reaching
  // the panels).
  auto* compactTabs = new CompactTabStyle;
  compactTabs->setParent(side);
  side->tabBar()->setStyle(compactTabs);
  sidePanel_ = side;

  auto* sideDock = new QDockWidget("Method and examples");
  sideDock->setObjectName("sideDock");
  sideDock->setWidget(side);
  sideDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::RightDockWidgetArea, sideDock);
  // The side panel runs the window's full height (its tasks scroll otherwise); the plots sit
  // under the canvas only.
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  sideDock_ = sideDock;

  plots_ = new PlotPanel(*document_);
  // Small enough that the canvas keeps half of a 700-line screen in presentation mode.
  plots_->setMinimumHeight(110);
  auto* plotDock = new QDockWidget("Plots");
  plotDock->setObjectName("plotDock");
  plotDock->setWidget(plots_);
  plotDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, plotDock);
  plotDock_ = plotDock;
  // The compare table is wide (nine figures per arm): it shares the bottom area with the plots.
  compare_ = new ComparePanel(*document_);
  compare_->setMinimumHeight(plots_->minimumHeight());  // the two share the bottom area
  auto* compareDock = new QDockWidget("Compare");
  compareDock->setObjectName("compareDock");
  compareDock->setWidget(compare_);
  compareDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, compareDock);
  tabifyDockWidget(plotDock, compareDock);
  // Their tabs name them: a title bar above would take 25 lines from the canvas on a 700-line
  // projector (drag a tab to float the panel).
  for (QDockWidget* dock : {plotDock, compareDock})
    dock->setTitleBarWidget(new QWidget);
  plotDock->raise();
  compareDock_ = compareDock;

  status_ = new StatusLabel(2);
  // What is under the pointer is shown on the canvas itself, at its bottom-right corner (the
  // scale bar has the left one): a line of its own under the plots cost the canvas 30 lines on
  // a projector, and the eye is on the canvas while hovering anyway.
  hover_ = new QLabel(canvas_);
  hover_->setObjectName("hoverLine");
  hover_->setAttribute(Qt::WA_TransparentForMouseEvents);
  hover_->setWordWrap(true);
  hover_->setStyleSheet(
      "QLabel { background: rgba(255, 255, 255, 215); border: 1px solid #b0b0b0;"
      " border-radius: 3px; padding: 2px 6px; color: #202020; }");
  hover_->hide();
  canvas_->installEventFilter(this);
  readout_ = new StatusReadout(*document_, *canvas_);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(readout_, 1);  // both halves wrap when the text is large

  buildMenus();
  wireCanvas();
  wirePanels();
  wireUndo();
  connect(document_, &SceneDocument::statusChanged, this, &MainWindow::showDocumentStatus);
  connect(document_, &SceneDocument::sceneChanged, canvas_, [this] { canvas_->update(); });
  showDocumentStatus();
  resize(1500, 950);
  fitToScreen();
  resizeDocks({plotDock}, {240}, Qt::Vertical);  // balanceDocks() trims it on short screens
  wireInsightPanels();
  // Last: the saved dock layout names docks that the lines above create.
  restoreSettings();
  // Until a file or an example is opened, Reset to the example brings back the start-up scene.
  rememberLoadedScene();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  QMenu* fresh = file->addMenu("&New");
  fresh->setObjectName("newSceneMenu");
  for (const ArmPreset& preset : armPresets()) {
    const QString key = QString::fromStdString(preset.key);
    QAction* action = fresh->addAction(QString::fromStdString(preset.title), this,
                                       [this, key] { showRequestResult(newScene(key)); });
    action->setObjectName("new-" + key);
    if (preset.key == "PRR")
      action->setShortcut(QKeySequence::New);
  }
  file->addAction(
      "&Open scenario…", this,
      [this] {
        const QString path = QFileDialog::getOpenFileName(this, "Open scenario", lastDirectory(),
                                                          "Scenarios (*.json)");
        if (!path.isEmpty())
          openScenario(path);
      },
      QKeySequence::Open);
  buildFileActions(file);
  file->addSeparator();
  // Through close(), not QApplication::quit(): closeEvent() asks about unsaved changes and
  // saves the settings, whichever way the user leaves.
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* arm = menuBar()->addMenu("&Arm");
  arm->addAction("&Edit arm…", this, &MainWindow::showArmEditor);
  buildPathMenu();

  QMenu* run = menuBar()->addMenu("&Run");
  run->addAction(
      "Play / pause", this, [this] { document_->setRunning(!document_->running()); },
      QKeySequence(Qt::Key_Space));
  run->addAction(
      "Step forward", this,
      [this] {
        if (document_->mode() == RunMode::Trajectory)
          document_->stepCursor(1);
        else
          document_->step();
      },
      QKeySequence(Qt::Key_Right));
  run->addAction(
      "Step back", this, [this] { document_->stepCursor(-1); }, QKeySequence(Qt::Key_Left));
  run->addAction(
      "Reset", this, [this] { document_->reset(); }, QKeySequence(Qt::Key_Home));
  run->addAction("Reset to the &example", this,
                 [this] { showRequestResult(resetToLoadedScene()); });
  run->addAction(
      "Plan trajectory", this, [this] { showRequestResult(document_->planTrajectory()); },
      QKeySequence(Qt::CTRL + Qt::Key_P));

  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("&Fit to scene", canvas_, &ArmCanvas::fitToScene, QKeySequence(Qt::Key_F));
  view->addMenu(canvas_->legendMenu());
  QAction* pose = view->addAction("&Pose mode (drag links)");
  pose->setCheckable(true);
  pose->setShortcut(QKeySequence(Qt::Key_P));
  connect(pose, &QAction::toggled, canvas_, &ArmCanvas::setPoseMode);
  QAction* rates = view->addAction("Show joint &rates");
  rates->setCheckable(true);
  rates->setChecked(true);
  connect(rates, &QAction::toggled, canvas_, &ArmCanvas::setShowRates);
  QAction* ellipse = view->addAction("&Manipulability ellipse");
  ellipse->setCheckable(true);
  ellipse->setShortcut(QKeySequence(Qt::Key_M));
  connect(ellipse, &QAction::toggled, canvas_, &ArmCanvas::setShowManipulability);
  QAction* nullSpace = view->addAction("&Null-space direction");
  nullSpace->setCheckable(true);
  nullSpace->setShortcut(QKeySequence(Qt::Key_N));
  connect(nullSpace, &QAction::toggled, canvas_, &ArmCanvas::setShowNullSpace);
  QAction* workspace = view->addAction("&Workspace (reachable area)");
  workspace->setObjectName("viewWorkspace");
  workspace->setCheckable(true);
  workspace->setShortcut(QKeySequence(Qt::Key_W));
  QAction* singular = view->addAction(
      QString("&Singularities (σ_min of J_e < %1 m)").arg(WorkspaceOverlay::kSingularityThreshold));
  singular->setObjectName("viewSingularities");
  singular->setCheckable(true);
  singular->setShortcut(QKeySequence(Qt::Key_S));
  const auto showShading = [this, workspace, singular] {
    canvas_->setShowWorkspace(workspace->isChecked(), singular->isChecked());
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
  connect(presentation_, &QAction::toggled, this, [this, normalFont](bool on) {
    canvas_->setPresentation(on);
    QFont font = normalFont;
    if (on)
      font.setPointSizeF(15.0);
    QApplication::setFont(font);
    // Larger text makes the tabs wider and the controls taller: re-balance once the new font
    // has reached the layouts.
    QTimer::singleShot(0, this, &MainWindow::balanceDocks);
  });

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&How to use", this, [this] {
    QMessageBox::information(
        this, "Redundancy Lab",
        "Drag the red target: in live mode the arm follows it with the chosen method.\n"
        "Drag an obstacle to move it; drag its dashed ring, or turn the wheel over it, to "
        "change its radius. Right-click to add or remove obstacles.\n"
        "Drag the square (limit) and round (buffer) handles of a joint's gauge.\n"
        "Pose mode (P): drag a link to set the posture.\n"
        "Trajectory mode: Plan runs Sec. 2.3 from the current posture; play, step and scrub.\n"
        "Path menu: draw a path with the mouse (D) or take a circle around the target; in "
        "trajectory mode drag the path's dots (a circle's centre cross and far dot).\n"
        "Arm tab: edit the joints; with the tab in front, drag a link's square end to set its "
        "length.\n"
        "Keys: Space play/pause, Left/Right step, Home reset, F fit, L legend, F5 presentation,\n"
        "W workspace, S singularities (computed in the background after an arm edit).");
  });
  help->addAction("Canvas &key", this, &MainWindow::showCanvasKey);
  help->addSeparator();
  help->addAction("&About Redundancy Lab", this, &MainWindow::showAbout);
}

void MainWindow::buildPathMenu() {
  QMenu* path = menuBar()->addMenu("Pat&h");
  path->setObjectName("pathMenu");
  QAction* draw = path->addAction("&Draw with the mouse");
  draw->setObjectName("path-draw");
  draw->setCheckable(true);
  draw->setShortcut(QKeySequence(Qt::Key_D));
  draw->setToolTip("Press and drag on the canvas; the run then follows the path (Esc: cancel)");
  connect(draw, &QAction::toggled, canvas_, &ArmCanvas::setDrawingPath);
  connect(canvas_, &ArmCanvas::drawingPathChanged, draw, &QAction::setChecked);
  path->addAction("&Straight line to the target", this,
                  [this] { showRequestResult(document_->setPath(TrajectoryPath{})); })
      ->setObjectName("path-line");
  path->addAction("&Circle around the target", this,
                  [this] {
                    TrajectoryPath circle;
                    circle.type = PathType::Circle;
                    circle.centre = document_->target().head<2>();
                    const TrajectoryPath& current = document_->scenario().plan.path;
                    if (current.type == PathType::Circle) {
                      circle.cycles = current.cycles;
                      circle.direction = current.direction;
                    }
                    showRequestResult(document_->setPath(circle));
                  })
      ->setObjectName("path-circle");
  QMenu* cycles = path->addMenu("Circle c&ycles");
  for (int k : {1, 2, 3, 5}) {
    cycles
        ->addAction(QString::number(k), this,
                    [this, k] {
                      TrajectoryPath circle = document_->scenario().plan.path;
                      if (circle.type != PathType::Circle) {
                        showRequestResult(
                            "cycles: the path is not a circle (Path > Circle around the target)");
                        return;
                      }
                      circle.cycles = k;
                      showRequestResult(document_->setPath(circle));
                    })
        ->setObjectName(QString("path-cycles-%1").arg(k));
  }
  path->addAction("Reverse the circle's direction", this,
                  [this] {
                    TrajectoryPath circle = document_->scenario().plan.path;
                    if (circle.type != PathType::Circle) {
                      showRequestResult(
                          "direction: the path is not a circle (Path > Circle around the target)");
                      return;
                    }
                    circle.direction = circle.direction == CircleDirection::Clockwise
                                           ? CircleDirection::CounterClockwise
                                           : CircleDirection::Clockwise;
                    showRequestResult(document_->setPath(circle));
                  })
      ->setObjectName("path-reverse");
}

void MainWindow::wireCanvas() {
  SceneDocument& d = *document_;
  connect(canvas_, &ArmCanvas::pathRequested, this,
          [this, &d](const TrajectoryPath& path) { showRequestResult(d.setPath(path)); });
  connect(canvas_, &ArmCanvas::linkLengthRequested, this, [this, &d](int joint, double length) {
    showRequestResult(d.setLinkLength(joint, length));
  });
  connect(canvas_, &ArmCanvas::targetDragRequested, this,
          [this, &d](const Eigen::Vector2d& p) { showRequestResult(d.setTarget(p)); });
  connect(canvas_, &ArmCanvas::taskRateRequested, this,
          [this, &d](const Eigen::Vector2d& v) { showRequestResult(d.setTaskRate(v)); });
  connect(canvas_, &ArmCanvas::obstacleMoveRequested, this,
          [this, &d](int i, const Eigen::Vector2d& c) { showRequestResult(d.moveObstacle(i, c)); });
  connect(canvas_, &ArmCanvas::obstacleVelocityRequested, this,
          [this, &d](int i, const Eigen::Vector2d& v) {
            showRequestResult(d.setObstacleVelocity(i, v));
          });
  connect(canvas_, &ArmCanvas::obstacleRadiusRequested, this,
          [this, &d](int i, double r) { showRequestResult(d.setObstacleRadius(i, r)); });
  connect(canvas_, &ArmCanvas::addObstacleRequested, this,
          [this, &d](const Eigen::Vector2d& c) { showRequestResult(d.addObstacle(c, 0.1)); });
  connect(canvas_, &ArmCanvas::removeObstacleRequested, this,
          [this, &d](int i) { showRequestResult(d.removeObstacle(i)); });
  connect(canvas_, &ArmCanvas::jointLimitsRequested, this,
          [this, &d](int joint, const JointLimits& limits) {
            showRequestResult(d.setJointLimits(joint, limits));
          });
  connect(canvas_, &ArmCanvas::jointValueRequested, this, [this, &d](int joint, double value) {
    showRequestResult(d.setJointValue(joint, value));
  });
  connect(canvas_, &ArmCanvas::jointHoldRequested, this,
          [this, &d](int joint) { showRequestResult(d.holdJoint(joint)); });
  connect(canvas_, &ArmCanvas::jointReleaseRequested, this, [&d] { d.releaseJoint(); });
  connect(canvas_, &ArmCanvas::hoverTextChanged, this, [this](const QString& text) {
    hover_->setText(text);
    placeHoverLine();
  });
}

void MainWindow::wirePanels() {
  SceneDocument& d = *document_;
  SolverPanel* panel = solverPanel_;
  connect(panel, &SolverPanel::methodRequested, this,
          [panel, &d](Method method) { panel->showResult(d.setMethod(method)); });
  connect(panel, &SolverPanel::settingsRequested, this,
          [panel, &d](const ResolverSettings& s) { panel->showResult(d.setSettings(s)); });
  connect(panel, &SolverPanel::taskRequested, this,
          [panel, &d](SceneTask task, bool on) { panel->showResult(d.setTaskEnabled(task, on)); });
  connect(panel, &SolverPanel::taskWeightRequested, this,
          [panel, &d](SceneTask task, double w) { panel->showResult(d.setTaskWeight(task, w)); });
  connect(panel, &SolverPanel::criticalPointRuleRequested, this,
          [panel, &d](CriticalPointRule rule) { panel->showResult(d.setCriticalPointRule(rule)); });
  connect(panel, &SolverPanel::recoveryGainRequested, this,
          [panel, &d](double gain) { panel->showResult(d.setRecoveryGain(gain)); });
  connect(panel, &SolverPanel::costParametersRequested, this,
          [panel, &d](double p, double k) { panel->showResult(d.setCostParameters(p, k)); });
  connect(panel, &SolverPanel::liveOptionsRequested, this,
          [panel, &d](const LiveStepOptions& o) { panel->showResult(d.setLiveOptions(o)); });

  RunControls* controls = runControls_;
  connect(controls, &RunControls::modeRequested, this,
          [this, &d](RunMode mode) { showRequestResult(d.setMode(mode)); });
  connect(controls, &RunControls::runningRequested, &d, &SceneDocument::setRunning);
  connect(controls, &RunControls::stepRequested, this, [&d](int delta) {
    if (d.mode() == RunMode::Trajectory)
      d.stepCursor(delta);
    else if (delta > 0)
      d.step();
  });
  connect(controls, &RunControls::resetRequested, &d, &SceneDocument::reset);
  connect(controls, &RunControls::cancelPlanningRequested, &d, &SceneDocument::cancelPlanning);
  connect(controls, &RunControls::planRequested, this,
          [this, &d] { showRequestResult(d.planTrajectory()); });
  connect(controls, &RunControls::planParametersRequested, this,
          [controls, &d](double T, int N, double alpha, Integrator integrator) {
            controls->showResult(d.setPlan(T, N, alpha, integrator));
          });
  connect(controls, &RunControls::cursorRequested, &d, &SceneDocument::setCursor);

  connect(compare_, &ComparePanel::addVariantRequested, this,
          [this, &d](const QString& label) { showRequestResult(d.addVariant(label)); });
  connect(compare_, &ComparePanel::removeVariantRequested, this,
          [this, &d](int index) { showRequestResult(d.removeVariant(index)); });
  connect(examples_, &ExampleBrowser::loadRequested, this, &MainWindow::openScenario);
  connect(&d, &SceneDocument::sceneChanged, examples_,
          [this, &d] { examples_->markLoaded(QString::fromStdString(d.scenario().name)); });
  connect(examples_, &ExampleBrowser::openFileRequested, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, "Open scenario", lastDirectory(), "Scenarios (*.json)");
    if (!path.isEmpty())
      openScenario(path);
  });
}

QString MainWindow::newScene(const QString& key) {
  for (const ArmPreset& preset : armPresets()) {
    if (QString::fromStdString(preset.key) != key)
      continue;
    const QString problem = document_->loadScenario(newScenario(preset));
    if (!problem.isEmpty())
      return problem;
    rememberLoadedScene();
    canvas_->fitToScene();
    // Not written anywhere yet: Save asks for a file.
    currentFile_.clear();
    updateTitle();
    return QString();
  }
  return "no preset arm named " + key;
}

void MainWindow::showArmEditor() {
  if (armEditor_ == nullptr)
    return;
  sideDock_->show();
  sideDock_->raise();
  sidePanel_->setCurrentWidget(armEditor_);
}

QString MainWindow::openScenario(const QString& path) {
  const QString problem = document_->loadScenarioFile(path);
  if (problem.isEmpty())
    showOpenedScene(path);
  return problem;
}

void MainWindow::showOpenedScene(const QString& path) {
  rememberLoadedScene();
  canvas_->fitToScene();
  adoptFile(path);
  openComparisonPlanned();
}

void MainWindow::openComparisonPlanned() {
  if (document_->ghosts().empty())
    return;
  // A comparison is of runs (Sec. 2.3: the same plan for every arm): open it planned, in
  // trajectory mode, with its table in front.
  showRequestResult(document_->planTrajectory());
  compareDock_->raise();
}

void MainWindow::setPresentation(bool on) {
  presentation_->setChecked(on);
}

void MainWindow::showRequestResult(const QString& problem) {
  if (problem.isEmpty())
    return;
  status_->showText("<span style='color:#b03000'><b>Refused:</b> " + problem.toHtmlEscaped() +
                    "</span>");
  // Also where the class is looking: a banner on the canvas that fades.
  canvas_->showBanner("Refused: " + problem);
}

void MainWindow::showDocumentStatus() {
  const QString text = document_->statusMessage().toHtmlEscaped().replace("\n", "<br>");
  status_->showText(
      document_->statusIsError() ? "<span style='color:#b03000'><b>" + text + "</b></span>" : text);
}

// ---- Files, undo and settings -----------------------------------------------------------

namespace {

// Settings keys; main.cpp names the organisation and application they are stored under.
constexpr const char* kGeometryKey = "window/geometry";
constexpr const char* kStateKey = "window/state";
constexpr const char* kPresentationKey = "view/presentation";
constexpr const char* kLegendKey = "view/legend";
constexpr const char* kLegendCornerKey = "view/legendCorner";
constexpr const char* kLastDirectoryKey = "files/lastDirectory";

QString withSuffix(const QString& path, const QString& suffix) {
  return QFileInfo(path).suffix().isEmpty() ? path + "." + suffix : path;
}

}  // namespace

void MainWindow::buildFileActions(QMenu* file) {
  recent_ = std::make_unique<RecentFiles>();
  recentMenu_ = file->addMenu("Open &recent");
  // Checked each time the menu opens, so a file deleted meanwhile is never offered.
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction("&Save", this, &MainWindow::saveOrSaveAs, QKeySequence::Save);
  file->addAction("Save &as…", this, &MainWindow::chooseFileAndSave,
                  QKeySequence(Qt::CTRL + Qt::SHIFT + Qt::Key_S));
  file->addSeparator();
  file->addAction("Export &trajectory as CSV…", this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, "Export trajectory", lastDirectory() + "/trajectory.csv", "CSV (*.csv)");
    if (!path.isEmpty())
      exportTrajectory(withSuffix(path, "csv"));
  });
  file->addAction("Export &plot as PNG/PDF…", this, [this] {
    QString filter = "PNG image (*.png)";
    const QString path =
        QFileDialog::getSaveFileName(this, "Export plot", lastDirectory() + "/plot.png",
                                     "PNG image (*.png);;PDF document (*.pdf)", &filter);
    if (!path.isEmpty())
      exportCurrentPlot(withSuffix(path, filter.startsWith("PDF") ? "pdf" : "png"));
  });
}

void MainWindow::rebuildRecentMenu() {
  const QStringList missing = recent_->dropMissing();
  if (!missing.isEmpty())
    status_->showText("Taken off the recent files, no longer there: " +
                      QDir::toNativeSeparators(missing.join(", ")).toHtmlEscaped());
  recentMenu_->clear();
  int number = 0;
  for (const QString& path : recent_->paths()) {
    const QFileInfo info(path);
    const QString text = QString("&%1 %2  (%3)")
                             .arg(++number)
                             .arg(info.fileName(), QDir::toNativeSeparators(info.absolutePath()));
    recentMenu_->addAction(text, this, [this, path] { openRecentFile(path); });
  }
  recentMenu_->setEnabled(!recent_->paths().isEmpty());
}

QStringList MainWindow::recentFiles() const {
  return recent_->paths();
}

bool MainWindow::openRecentFile(const QString& path) {
  if (!QFileInfo::exists(path)) {
    recent_->remove(path);
    rebuildRecentMenu();
    showFileProblem("Open recent",
                    QString("%1 no longer exists, so it was taken off the recent files.")
                        .arg(QDir::toNativeSeparators(path)));
    return false;
  }
  // The document reports a file it cannot read in the status line and keeps the scene.
  if (!document_->loadScenarioFile(path).isEmpty())
    return false;
  showOpenedScene(path);
  return true;
}

void MainWindow::adoptFile(const QString& path) {
  // A built-in example (":/scenarios/...") cannot be written back: Save asks for a file.
  if (path.startsWith(':')) {
    currentFile_.clear();
  } else {
    currentFile_ = QFileInfo(path).absoluteFilePath();
    recent_->add(currentFile_);
    rebuildRecentMenu();
    rememberDirectory(currentFile_);
  }
  undo_->stack().setClean();
  updateTitle();
}

void MainWindow::saveOrSaveAs() {
  if (currentFile_.isEmpty())
    chooseFileAndSave();
  else
    saveScenarioAs(currentFile_);
}

void MainWindow::chooseFileAndSave() {
  const QString suggested =
      currentFile_.isEmpty()
          ? lastDirectory() + "/" + QString::fromStdString(document_->scenario().name) + ".json"
          : currentFile_;
  const QString path =
      QFileDialog::getSaveFileName(this, "Save scene", suggested, "Scenarios (*.json)");
  if (!path.isEmpty())
    saveScenarioAs(withSuffix(path, "json"));
}

bool MainWindow::saveScenarioAs(const QString& path) {
  QString problem = writeScenarioFile(document_->currentScenario(), path);
  if (!problem.isEmpty())
    problem += "\nThe scene is still open; save it elsewhere.";
  if (!reportWrite("Save scene", problem, "Saved", path))
    return false;
  adoptFile(path);
  return true;
}

bool MainWindow::exportTrajectory(const QString& path) {
  return reportWrite("Export trajectory", writeTrajectoryCsvFile(*document_, path),
                     "Trajectory written to", path);
}

bool MainWindow::exportCurrentPlot(const QString& path) {
  // PlotPanel keeps its tabs to itself; the front tab is the one whose page is a plot.
  PlotKind kind = PlotKind::JointPositions;
  for (const QTabWidget* tabs : plots_->findChildren<QTabWidget*>())
    for (int i = 0; i < PlotPanel::kPlotCount; ++i)
      if (tabs->currentWidget() == plots_->plot(static_cast<PlotKind>(i)))
        kind = static_cast<PlotKind>(i);
  return reportWrite("Export plot", plots_->exportPlot(kind, path), "Plot written to", path);
}

bool MainWindow::reportWrite(const QString& title, const QString& problem, const QString& done,
                             const QString& path) {
  if (!problem.isEmpty()) {
    showFileProblem(title, problem);
    return false;
  }
  rememberDirectory(path);
  status_->showText(done + " " + QDir::toNativeSeparators(path).toHtmlEscaped());
  return true;
}

QMessageBox* MainWindow::showCommandLineProblem(const QString& problem) {
  auto* box = new QMessageBox(
      QMessageBox::Warning, "Redundancy Lab",
      "Not everything the command line asked for could be done:", QMessageBox::Ok, this);
  box->setObjectName("commandLineProblem");
  box->setInformativeText(problem);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal without a nested event loop, as showFileProblem()
  return box;
}

void MainWindow::showFileProblem(const QString& title, const QString& problem) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, problem, QMessageBox::Ok, this);
  box->setObjectName("fileProblem");
  box->setAttribute(Qt::WA_DeleteOnClose);
  // open(), not exec(): window-modal without a nested event loop, so the live loop keeps its
  // timing and a test can read the box and close it.
  box->open();
}

void MainWindow::wireUndo() {
  undo_ = new SceneUndo(*document_, this);
  connect(canvas_, &ArmCanvas::dragStarted, undo_, &SceneUndo::beginDrag);
  connect(canvas_, &ArmCanvas::dragFinished, undo_, &SceneUndo::endDrag);
  connect(undo_, &SceneUndo::restoreFailed, this, &MainWindow::showRequestResult);
  connect(&undo_->stack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);

  // Edit sits after File, as in every desktop app.
  auto* edit = new QMenu("&Edit", this);
  menuBar()->insertMenu(menuBar()->actions().value(1), edit);
  QAction* undo = undo_->stack().createUndoAction(edit, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->stack().createRedoAction(edit, "&Redo");
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL + Qt::SHIFT + Qt::Key_Z), QKeySequence(Qt::CTRL + Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  updateTitle();
}

void MainWindow::updateTitle() {
  const QString name = currentFile_.isEmpty() ? QString() : QFileInfo(currentFile_).fileName();
  setWindowTitle(name.isEmpty() ? "Redundancy Lab[*]" : name + "[*] — Redundancy Lab");
  setWindowModified(undo_ != nullptr && !undo_->stack().isClean());
}

QString MainWindow::lastDirectory() const {
  return QSettings().value(kLastDirectoryKey, QDir::homePath()).toString();
}

void MainWindow::rememberDirectory(const QString& path) {
  QSettings().setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
}

void MainWindow::restoreSettings() {
  const QSettings settings;
  restoreGeometry(settings.value(kGeometryKey).toByteArray());
  fitToScreen();  // a layout saved on a larger screen must not open past this one
  restoreState(settings.value(kStateKey).toByteArray());
  presentation_->setChecked(settings.value(kPresentationKey, false).toBool());
  canvas_->setLegendVisible(settings.value(kLegendKey, true).toBool());
  const int corner = settings.value(kLegendCornerKey, int{Qt::TopRightCorner}).toInt();
  if (corner >= Qt::TopLeftCorner && corner <= Qt::BottomRightCorner)
    canvas_->setLegendCorner(static_cast<Qt::Corner>(corner));
}

void MainWindow::fitToScreen() {
  const QScreen* screen = QGuiApplication::primaryScreen();
  if (!screen)
    return;
  const QRect available = screen->availableGeometry();
  // The frame (title bar, borders) comes on top of the widget's size.
  const QSize room = available.size() - (frameGeometry().size() - geometry().size());
  if (width() > room.width() || height() > room.height())
    resize(std::min(width(), room.width()), std::min(height(), room.height()));
  if (!available.contains(frameGeometry()))
    move(available.topLeft());
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched == canvas_ &&
      (event->type() == QEvent::Resize || event->type() == QEvent::FontChange))
    placeHoverLine();
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::placeHoverLine() {
  if (hover_->text().isEmpty()) {
    hover_->hide();
    return;
  }
  const int margin = 6;
  const int width = std::min(hover_->sizeHint().width(), canvas_->width() * 3 / 5);
  const int fitted = hover_->heightForWidth(width);
  const int height = fitted > 0 ? fitted : hover_->sizeHint().height();
  // The bottom-right corner (the scale bar has the bottom-left one), or the top-left one when
  // the legend sits there.
  QRect place(canvas_->width() - width - margin, canvas_->height() - height - margin, width,
              height);
  if (canvas_->legendRect().toAlignedRect().intersects(place))
    place.moveTopLeft(QPoint(margin, margin));
  hover_->setGeometry(place);
  hover_->show();
  hover_->raise();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // After the layout has followed the new size; a user's own drag of a dock's edge is not a
  // resize of the window and is left alone.
  QTimer::singleShot(0, this, &MainWindow::balanceDocks);
}

void MainWindow::balanceDocks() {
  if (!sidePanel_ || !sideDock_->isVisible() || sideDock_->isFloating())
    return;
  // Tabs, plus the frame and the dock's margins around them.
  const int tabsWidth = sidePanel_->tabBar()->sizeHint().width() + 16;
  const int sideWidth = std::max(sidePanel_->minimumWidth(), std::min(tabsWidth, width() * 9 / 20));
  if (std::abs(sideDock_->width() - sideWidth) > 2)
    resizeDocks({sideDock_}, {sideWidth}, Qt::Horizontal);
  if (!plotDock_->isVisible() || plotDock_->isFloating())
    return;
  const int want = height() / 2;
  const int missing = want - canvas_->height();
  if (missing > 0)
    resizeDocks({plotDock_},
                {std::max(plotDock_->minimumSizeHint().height(), plotDock_->height() - missing)},
                Qt::Vertical);
}

void MainWindow::saveWindowSettings() const {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState());
  settings.setValue(kPresentationKey, presentation_->isChecked());
  settings.setValue(kLegendKey, canvas_->legendVisible());
  settings.setValue(kLegendCornerKey, int{canvas_->legendCorner()});
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!settleUnsavedChanges()) {
    event->ignore();
    return;
  }
  saveWindowSettings();
  QMainWindow::closeEvent(event);
}

// ---- Quitting, Help and Reset to the example --------------------------------------------

void MainWindow::setUnsavedChangesQuestion(UnsavedChangesQuestion question) {
  unsavedChangesQuestion_ = std::move(question);
}

bool MainWindow::hasUnsavedChanges() const {
  return !undo_->stack().isClean();
}

bool MainWindow::settleUnsavedChanges() {
  if (!hasUnsavedChanges())
    return true;
  QMessageBox::StandardButton answer = QMessageBox::Cancel;
  if (unsavedChangesQuestion_) {
    answer = unsavedChangesQuestion_(*this);
  } else {
    const QString name =
        currentFile_.isEmpty() ? QString("The scene") : QFileInfo(currentFile_).fileName();
    QMessageBox box(QMessageBox::Warning, "Unsaved changes",
                    name + " has changes that are not saved. Save them before quitting?",
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName("unsavedChanges");
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    answer = static_cast<QMessageBox::StandardButton>(box.exec());
  }
  if (answer == QMessageBox::Discard)
    return true;
  if (answer != QMessageBox::Save)
    return false;
  saveOrSaveAs();
  // A Save As dialog cancelled, or a write that failed (its message box is open): stay.
  return !hasUnsavedChanges();
}

void MainWindow::rememberLoadedScene() {
  loadedScene_ = document_->snapshot();
}

QString MainWindow::resetToLoadedScene() {
  if (sameSnapshot(document_->snapshot(), loadedScene_)) {
    status_->showText("The scene is already as it was loaded.");
    return {};
  }
  // The reload is one LoadScene edit; the macro gives its undo step the menu's name.
  QUndoStack& stack = undo_->stack();
  stack.beginMacro("Reset to the example");
  const QString problem = document_->loadScenario(loadedScene_.scenario);
  stack.endMacro();
  if (problem.isEmpty()) {
    canvas_->fitToScene();
    openComparisonPlanned();
  }
  return problem;
}

QMessageBox* MainWindow::showInformation(const QString& name, const QString& title,
                                         const QString& text) {
  // One box of each kind: asking again raises the open one.
  for (QMessageBox* open : findChildren<QMessageBox*>(name)) {
    if (open->isVisible()) {
      open->raise();
      return open;
    }
  }
  auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Close, this);
  box->setObjectName(name);
  box->setTextFormat(Qt::RichText);
  box->setAttribute(Qt::WA_DeleteOnClose);
  // open(), as for the file problems: no nested event loop, so the live loop keeps running.
  box->open();
  return box;
}

QMessageBox* MainWindow::showAbout() {
  return showInformation("about", "About Redundancy Lab", aboutText(applicationVersionText()));
}

QMessageBox* MainWindow::showCanvasKey() {
  return showInformation("canvasKey", "Canvas key", canvasKeyText());
}

void MainWindow::wireInsightPanels() {
  // The side dock's tab widget is the one that holds the solver panel. The panels only read
  // the document, so adding them is all the wiring they need.
  QTabWidget* side = nullptr;
  for (QTabWidget* tabs : findChildren<QTabWidget*>())
    if (tabs->isAncestorOf(solverPanel_) && tabs->indexOf(examples_) >= 0)
      side = tabs;
  if (side == nullptr)
    return;
  svdPanel_ = new SvdPanel(*document_);
  matrixInspector_ = new MatrixInspector(*document_);
  side->addTab(svdPanel_, "SVD");
  side->addTab(matrixInspector_, "Matrices");
  selfMotion_ = new SelfMotionPanel(*document_);
  side->addTab(selfMotion_, "Self-motion");
  armEditor_ = new ArmEditorPanel(*document_);
  side->insertTab(side->indexOf(examples_), armEditor_, "Arm");
  // With the Arm tab in front the links' ends on the canvas edit their lengths.
  connect(side, &QTabWidget::currentChanged, this,
          [this, side] { canvas_->setArmEditing(side->currentWidget() == armEditor_); });
  connect(armEditor_, &ArmEditorPanel::armRequested, this,
          [this](const ArmModel& arm) { armEditor_->showResult(document_->setArm(arm)); });
  connect(selfMotion_, &SelfMotionPanel::postureRequested, this,
          [this](const Eigen::VectorXd& q) { showRequestResult(document_->setPosture(q)); });
  // One slider drag, one undo step, as for the canvas's drags.
  connect(selfMotion_, &SelfMotionPanel::dragStarted, undo_, &SceneUndo::beginDrag);
  connect(selfMotion_, &SelfMotionPanel::dragFinished, undo_, &SceneUndo::endDrag);
}

}  // namespace redlab::gui
