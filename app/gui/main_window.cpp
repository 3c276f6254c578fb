#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include "arm_canvas.h"
#include "example_browser.h"
#include "matrix_inspector.h"
#include "plot_panel.h"
#include "run_controls.h"
#include "scene_document.h"
#include "solver_panel.h"
#include "status_readout.h"
#include "svd_panel.h"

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
  side->addTab(solverPanel_, "Solver");
  side->addTab(examples_, "Examples");
  auto* sideDock = new QDockWidget("Method and examples");
  sideDock->setObjectName("sideDock");
  sideDock->setWidget(side);
  sideDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::RightDockWidgetArea, sideDock);

  plots_ = new PlotPanel(*document_);
  plots_->setMinimumHeight(250);
  auto* plotDock = new QDockWidget("Plots");
  plotDock->setObjectName("plotDock");
  plotDock->setWidget(plots_);
  plotDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, plotDock);

  status_ = new QLabel;
  status_->setWordWrap(true);
  hover_ = new QLabel;
  readout_ = new StatusReadout(*document_, *canvas_);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(readout_);
  auto* hoverBar = new QToolBar("Pointer");
  hoverBar->setObjectName("hoverBar");
  hoverBar->addWidget(hover_);
  addToolBar(Qt::BottomToolBarArea, hoverBar);

  buildMenus();
  wireCanvas();
  wirePanels();
  connect(document_, &SceneDocument::statusChanged, this, &MainWindow::showDocumentStatus);
  connect(document_, &SceneDocument::sceneChanged, canvas_, [this] { canvas_->update(); });
  showDocumentStatus();
  resize(1500, 950);
  resizeDocks({plotDock}, {300}, Qt::Vertical);
  resizeDocks({sideDock}, {330}, Qt::Horizontal);
  wireInsightPanels();
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction(
      "&Open scenario…", this,
      [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, "Open scenario", {}, "Scenarios (*.json)");
        if (!path.isEmpty())
          openScenario(path);
      },
      QKeySequence::Open);
  file->addSeparator();
  file->addAction("&Quit", qApp, &QApplication::quit, QKeySequence::Quit);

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
  run->addAction(
      "Plan trajectory", this, [this] { showRequestResult(document_->planTrajectory()); },
      QKeySequence(Qt::CTRL + Qt::Key_P));

  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("&Fit to scene", canvas_, &ArmCanvas::fitToScene, QKeySequence(Qt::Key_F));
  QAction* pose = view->addAction("&Pose mode (drag links)");
  pose->setCheckable(true);
  pose->setShortcut(QKeySequence(Qt::Key_P));
  connect(pose, &QAction::toggled, canvas_, &ArmCanvas::setPoseMode);
  QAction* rates = view->addAction("Show joint &rates");
  rates->setCheckable(true);
  rates->setChecked(true);
  connect(rates, &QAction::toggled, canvas_, &ArmCanvas::setShowRates);
  presentation_ = view->addAction("P&resentation (large lines and text)");
  presentation_->setCheckable(true);
  presentation_->setShortcut(QKeySequence(Qt::Key_F5));
  connect(presentation_, &QAction::toggled, this, [this](bool on) {
    canvas_->setPresentation(on);
    QFont font = QApplication::font();
    font.setPointSizeF(on ? 15.0 : 10.0);
    QApplication::setFont(font);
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
        "Keys: Space play/pause, Left/Right step, Home reset, F fit, F5 presentation.");
  });
}

void MainWindow::wireCanvas() {
  SceneDocument& d = *document_;
  connect(canvas_, &ArmCanvas::targetDragRequested, this,
          [this, &d](const Eigen::Vector2d& p) { showRequestResult(d.setTarget(p)); });
  connect(canvas_, &ArmCanvas::taskRateRequested, this,
          [this, &d](const Eigen::Vector2d& v) { showRequestResult(d.setTaskRate(v)); });
  connect(canvas_, &ArmCanvas::obstacleMoveRequested, this,
          [this, &d](int i, const Eigen::Vector2d& c) { showRequestResult(d.moveObstacle(i, c)); });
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
  connect(canvas_, &ArmCanvas::postureRequested, this,
          [this, &d](const Eigen::VectorXd& q) { showRequestResult(d.setPosture(q)); });
  connect(canvas_, &ArmCanvas::hoverTextChanged, hover_, &QLabel::setText);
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
  connect(controls, &RunControls::planRequested, this,
          [this, &d] { showRequestResult(d.planTrajectory()); });
  connect(controls, &RunControls::planParametersRequested, this,
          [this, &d](double T, int N, double alpha, Integrator integrator) {
            showRequestResult(d.setPlan(T, N, alpha, integrator));
          });
  connect(controls, &RunControls::cursorRequested, &d, &SceneDocument::setCursor);

  connect(examples_, &ExampleBrowser::loadRequested, this, &MainWindow::openScenario);
  connect(examples_, &ExampleBrowser::openFileRequested, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, "Open scenario", {}, "Scenarios (*.json)");
    if (!path.isEmpty())
      openScenario(path);
  });
}

void MainWindow::openScenario(const QString& path) {
  if (document_->loadScenarioFile(path).isEmpty())
    canvas_->fitToScene();
}

void MainWindow::setPresentation(bool on) {
  presentation_->setChecked(on);
}

void MainWindow::showRequestResult(const QString& problem) {
  if (!problem.isEmpty())
    status_->setText("<span style='color:#b03000'><b>Refused:</b> " + problem.toHtmlEscaped() +
                     "</span>");
}

void MainWindow::showDocumentStatus() {
  const QString text = document_->statusMessage().toHtmlEscaped().replace("\n", "<br>");
  status_->setText(
      document_->statusIsError() ? "<span style='color:#b03000'><b>" + text + "</b></span>" : text);
}

void MainWindow::wireInsightPanels() {
  // The side dock's tab widget is the one that holds the solver panel. The panels only read
  // the document, so adding them is all the wiring they need.
  QTabWidget* side = nullptr;
  for (QTabWidget* tabs : findChildren<QTabWidget*>())
    if (tabs->indexOf(solverPanel_) >= 0)
      side = tabs;
  if (side == nullptr)
    return;
  svdPanel_ = new SvdPanel(*document_);
  matrixInspector_ = new MatrixInspector(*document_);
  side->addTab(svdPanel_, "SVD");
  side->addTab(matrixInspector_, "Matrices");
}

}  // namespace redlab::gui
