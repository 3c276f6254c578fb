// MainWindow's Lesson tab: where a step's requests go (the state to the document, not an edit;
// its view to the plots, the side tabs or the compare table; its marks to the canvas and the
// matrix inspector), and the presenter's keys.
#include <QAction>
#include <QDockWidget>
#include <QTabWidget>
#include <QTimer>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "panels/lesson_panel.h"
#include "panels/matrix_inspector.h"
#include "panels/self_motion_panel.h"
#include "panels/svd_panel.h"
#include "plots/plot_panel.h"

namespace redlab::gui {

void MainWindow::buildLessonTab() {
  lesson_ = new LessonPanel(*document_);
  // First, where a crowded bar (presentation mode on a 1280 px screen) still shows it; hidden
  // while the scene has no lesson, so the other tabs keep their room.
  QWidget* shown = sidePanel_->currentWidget();
  sidePanel_->insertTab(0, lesson_, "Lesson");
  sidePanel_->setTabVisible(0, false);
  sidePanel_->setCurrentWidget(shown);
  connect(lesson_, &LessonPanel::stateRequested, this,
          [this](const Scenario& scene, const LessonState& state) {
            showRequestResult(document_->showLessonState(scene, state));
          });
  connect(lesson_, &LessonPanel::timeRequested, this,
          [this](double time) { showRequestResult(document_->showLessonTime(time)); });
  // A step whose view is a side tab brings that tab to the front; every other step brings its
  // text back (a step before it may have left the SVD tab there). An exercise keeps its box in
  // front: the view it names would hide the question.
  connect(lesson_, &LessonPanel::viewRequested, this,
          [this](LessonView view, const QString& matrix) {
            const bool sideView = view == LessonView::Svd || view == LessonView::Matrices ||
                                  view == LessonView::SelfMotion;
            if (sideView && !lesson_->showsExercise()) {
              showLessonView(view, matrix);
              return;
            }
            if (!sideView)
              showLessonView(view, matrix);
            // Only a view tab gives way; a tab the user works in (Solver, Arm) stays.
            QWidget* front = sidePanel_->currentWidget();
            if (front == svdPanel_ || front == matrixInspector_ || front == selfMotion_)
              sidePanel_->setCurrentWidget(lesson_);
          });
  // The tab names the step, which a side view in front of it would otherwise hide.
  connect(lesson_, &LessonPanel::stepShown, this, [this](int step, int count) {
    sidePanel_->setTabText(sidePanel_->indexOf(lesson_),
                           QString("Lesson %1/%2").arg(step + 1).arg(count));
  });
  connect(lesson_, &LessonPanel::marksChanged, this,
          [this](const std::vector<LessonHighlight>& highlights, bool armLabels, bool ratesHidden,
                 const QString& matrix) {
            canvas_->setLessonMarks(highlights, armLabels, ratesHidden);
            matrixInspector_->setRatesHidden(ratesHidden);
            matrixInspector_->setHighlightedMatrix(matrix);
          });

  // A presenter's remote sends Page Down and Page Up: they walk the lesson whatever has the
  // focus (the number fields leave them to the window). Without a lesson they step the planned
  // run by one Δt, as Right and Left do, and leave a live run alone (a remote has no way to
  // see that the arm follows the target).
  auto* next = new QAction(tr("Next step (the lesson's, else one Δt of the run)"), this);
  next->setObjectName("lessonNext");
  next->setShortcut(QKeySequence(Qt::Key_PageDown));
  auto* back = new QAction(tr("Previous step (the lesson's, else one Δt of the run)"), this);
  back->setObjectName("lessonBack");
  back->setShortcut(QKeySequence(Qt::Key_PageUp));
  const auto presenterStep = [this](int delta) {
    if (lesson_->hasLesson()) {
      delta > 0 ? lesson_->next() : lesson_->back();
      return;
    }
    if (document_->mode() == RunMode::Trajectory)
      document_->stepCursor(delta);
  };
  for (QAction* action : {next, back}) {
    action->setShortcutContext(Qt::ApplicationShortcut);
    addAction(action);
  }
  connect(next, &QAction::triggered, this, [presenterStep] { presenterStep(+1); });
  connect(back, &QAction::triggered, this, [presenterStep] { presenterStep(-1); });
  connect(lesson_, &LessonPanel::lessonChanged, this, [this](bool hasLesson) {
    sidePanel_->setTabVisible(sidePanel_->indexOf(lesson_), hasLesson);
    // One tab more or less: the side panel's width follows its tabs.
    QTimer::singleShot(0, this, &MainWindow::balanceDocks);
    if (!hasLesson)
      return;
    sideDock_->show();
    sideDock_->raise();
    sidePanel_->setCurrentWidget(lesson_);
  });
}

void MainWindow::showLessonView(LessonView view, const QString& matrix) {
  const auto plot = [this](PlotKind kind) {
    plotDock_->show();
    plotDock_->raise();
    plots_->showPlot(kind);
  };
  const auto side = [this](QWidget* panel) {
    sideDock_->show();
    sideDock_->raise();
    sidePanel_->setCurrentWidget(panel);
  };
  switch (view) {
    case LessonView::None:
      return;
    case LessonView::JointPositions:
      return plot(PlotKind::JointPositions);
    case LessonView::JointRates:
      return plot(PlotKind::JointRates);
    case LessonView::Position:
      return plot(PlotKind::Position);
    case LessonView::Velocity:
      return plot(PlotKind::Velocity);
    case LessonView::TrackingError:
      return plot(PlotKind::TrackingError);
    case LessonView::Svd:
      return side(svdPanel_);
    case LessonView::Matrices:
      side(matrixInspector_);
      matrixInspector_->setHighlightedMatrix(matrix);
      return;
    case LessonView::SelfMotion:
      return side(selfMotion_);
    case LessonView::Compare:
      compareDock_->show();
      compareDock_->raise();
      return;
  }
}

}  // namespace redlab::gui
