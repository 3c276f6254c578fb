#include "main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>

#include <utility>

#include "canvas/arm_canvas.h"
#include "controls/compact_tab_style.h"
#include "controls/status_label.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "file_actions.h"
#include "help_texts.h"
#include "hover_line.h"
#include "main_menus.h"
#include "panels/arm_editor_panel.h"
#include "panels/compare_panel.h"
#include "panels/example_browser.h"
#include "panels/lesson_panel.h"
#include "panels/matrix_inspector.h"
#include "panels/run_controls.h"
#include "panels/self_motion_panel.h"
#include "panels/solver_panel.h"
#include "panels/status_readout.h"
#include "panels/svd_panel.h"
#include "plots/plot_panel.h"
#include "presentation_mode.h"
#include "screen_fit.h"
#include "window_messages.h"
#include "window_settings.h"

namespace redlab::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Redundancy Lab");
  document_ = new SceneDocument(this);
  buildLayout();
  undo_ = new SceneUndo(*document_, this);
  files_ = new FileActions(*this, *document_, *undo_, *status_, *plots_);
  menus_ =
      new MainMenus(*this, *files_, [this](const QString& problem) { showRequestResult(problem); });
  // Larger text makes the tabs wider and the controls taller: re-balance once the new font
  // has reached the layouts.
  connect(menus_->presentation(), &QAction::toggled, this,
          [this] { QTimer::singleShot(0, this, &MainWindow::balanceDocks); });
  wireCanvas();
  wirePanels();
  connect(files_, &FileActions::sceneLoaded, this, &MainWindow::showLoadedScene);
  connect(undo_, &SceneUndo::restoreFailed, this, &MainWindow::showRequestResult);
  connect(document_, &SceneDocument::statusChanged, this, &MainWindow::showDocumentStatus);
  connect(document_, &SceneDocument::sceneChanged, canvas_, [this] { canvas_->update(); });
  showDocumentStatus();
  resize(1500, 950);
  // Before the first show the frame is not known yet: a plausible one is reserved, and the
  // window fits again once the window manager has framed it (below).
  fitToScreen(*this);
  resizeDocks({plotDock_}, {kPlotHeight}, Qt::Vertical);  // balanceDocks() trims it if short
  buildInsightTabs();
  wireInsightPanels();
  buildLessonTab();
  // Last: the saved dock layout names docks that the lines above create.
  restoreWindowSettings(*this, *canvas_, *menus_->presentation(), [this] { fitToScreen(*this); });
  fitAgainOnceFramed(*this);
  // Until a file or an example is opened, Reset to the example brings back the start-up scene.
  files_->rememberLoadedScene();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildLayout() {
  canvas_ = new ArmCanvas(*document_);
  runControls_ = new RunControls(*document_);

  setCentralWidget(canvas_);
  // The run controls span the window above the canvas and the side panel: beside the side
  // panel, their two rows at presentation size left it a third of a 1024 px window (its
  // texts and tabs cut) and still cut off the run's time.
  auto* runBar = new QToolBar("Run");
  runBar->setObjectName("runBar");
  runBar->setMovable(false);
  runBar->setFloatable(false);
  runBar->toggleViewAction()->setVisible(false);  // no way to lose them from a context menu
  runControls_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  runBar->addWidget(runControls_);
  addToolBar(Qt::TopToolBarArea, runBar);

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
  // No tab stop of its own: it fills its page, so no focus mark could show around it, and it
  // scrolls to the field that Tab reaches anyway.
  solverScroll->setFocusPolicy(Qt::NoFocus);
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
  // The side panel runs the window's height under the run controls (its tasks scroll
  // otherwise); the plots sit under the canvas only.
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
  // What is under the pointer is shown on the canvas itself (hover_line.h).
  new HoverLine(*canvas_, *document_);
  readout_ = new StatusReadout(*document_, *canvas_);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(readout_, 1);  // both halves wrap when the text is large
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
          [panel, &d](SceneTask task, double k) { panel->showResult(d.setRecoveryGain(task, k)); });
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
          [this, &d] { examples_->markLoaded(d.scenario()); });
  connect(examples_, &ExampleBrowser::openFileRequested, files_, &FileActions::chooseAndOpen);
}

void MainWindow::buildInsightTabs() {
  // The panels only read the document: adding them is most of the wiring they need.
  svdPanel_ = new SvdPanel(*document_);
  matrixInspector_ = new MatrixInspector(*document_);
  sidePanel_->addTab(svdPanel_, "SVD");
  sidePanel_->addTab(matrixInspector_, "Matrices");
  selfMotion_ = new SelfMotionPanel(*document_);
  sidePanel_->addTab(selfMotion_, "Self-motion");
  armEditor_ = new ArmEditorPanel(*document_);
  sidePanel_->insertTab(sidePanel_->indexOf(examples_), armEditor_, "Arm");
}

void MainWindow::wireInsightPanels() {
  // With the Arm tab in front the links' ends on the canvas edit their lengths.
  connect(sidePanel_, &QTabWidget::currentChanged, this,
          [this] { canvas_->setArmEditing(sidePanel_->currentWidget() == armEditor_); });
  connect(armEditor_, &ArmEditorPanel::armRequested, this,
          [this](const ArmModel& arm) { armEditor_->showResult(document_->setArm(arm)); });
  connect(selfMotion_, &SelfMotionPanel::postureRequested, this,
          [this](const Eigen::VectorXd& q) { showRequestResult(document_->setPosture(q)); });
  // One drag, one undo step: the canvas's and the self-motion slider's.
  connect(canvas_, &ArmCanvas::dragStarted, undo_, &SceneUndo::beginDrag);
  connect(canvas_, &ArmCanvas::dragFinished, undo_, &SceneUndo::endDrag);
  connect(selfMotion_, &SelfMotionPanel::dragStarted, undo_, &SceneUndo::beginDrag);
  connect(selfMotion_, &SelfMotionPanel::dragFinished, undo_, &SceneUndo::endDrag);
}

void MainWindow::showArmEditor() {
  if (armEditor_ == nullptr)
    return;
  sideDock_->show();
  sideDock_->raise();
  sidePanel_->setCurrentWidget(armEditor_);
}

void MainWindow::showLoadedScene() {
  canvas_->fitToScene();
  if (lesson_->openLesson())
    return;  // its first step says what to show
  // The session opened the scene on its run already (planned and paused at t = 0); a
  // comparison brings its table to the front.
  if (!document_->ghosts().empty())
    compareDock_->raise();
}

void MainWindow::setPresentation(bool on) {
  menus_->presentation()->setChecked(on);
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

QMessageBox* MainWindow::showCommandLineProblem(const QString& problem) {
  return openWarning(*this, "commandLineProblem", "Redundancy Lab",
                     "Not everything the command line asked for could be done:", problem);
}

QMessageBox* MainWindow::showAbout() {
  return openInformation(*this, "about", "About Redundancy Lab",
                         aboutText(applicationVersionText()));
}

QMessageBox* MainWindow::showCanvasKey() {
  return openInformation(*this, "canvasKey", "Canvas key", canvasKeyText());
}

// ---- Files: passed on to FileActions ------------------------------------------------------

QString MainWindow::openScenario(const QString& path) {
  return files_->openScenario(path);
}
QString MainWindow::newScene(const QString& key) {
  return files_->newScene(key);
}
const QString& MainWindow::currentFile() const {
  return files_->currentFile();
}
bool MainWindow::saveScenarioAs(const QString& path) {
  return files_->saveScenarioAs(path);
}
bool MainWindow::openRecentFile(const QString& path) {
  return files_->openRecentFile(path);
}
QStringList MainWindow::recentFiles() const {
  return files_->recentFiles();
}
bool MainWindow::exportTrajectory(const QString& path) {
  return files_->exportTrajectory(path);
}
bool MainWindow::exportCurrentPlot(const QString& path) {
  return files_->exportCurrentPlot(path);
}
QString MainWindow::resetToLoadedScene() {
  return files_->resetToLoadedScene();
}
bool MainWindow::hasUnsavedChanges() const {
  return files_->hasUnsavedChanges();
}
void MainWindow::setUnsavedChangesQuestion(UnsavedChangesQuestion question) {
  FileActions::Question ask;
  if (question)
    ask = [this, question = std::move(question)] { return question(*this); };
  files_->setUnsavedChangesQuestion(std::move(ask));
}

// ---- The window's own events -----------------------------------------------------------

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->settleUnsavedChanges("quitting")) {
    event->ignore();
    return;
  }
  saveWindowSettings(*this, menus_->presentationMode().normalGeometry(), *canvas_,
                     *menus_->presentation());
  QMainWindow::closeEvent(event);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // After the layout has followed the new size; a user's own drag of a dock's edge is not a
  // resize of the window and is left alone.
  QTimer::singleShot(0, this, &MainWindow::balanceDocks);
}

void MainWindow::balanceDocks() {
  gui::balanceDocks(*this, {sideDock_, sidePanel_, plotDock_, canvas_});
}

}  // namespace redlab::gui
