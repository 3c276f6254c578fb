#include "panels/matrix_inspector.h"

#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QShowEvent>
#include <QVBoxLayout>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "canvas/canvas_style.h"
#include "panels/matrix_text_view.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/method_matrices.h"

namespace redlab::gui {
namespace {

// A lesson's frame around a matrix, its title and numbers as one block, in the canvas's
// highlight colours (canvas_style.h); the sheet names no font, so the labels keep theirs. Set
// only when it changes: a new sheet re-polishes the label, and the inspector refreshes 10 times
// a second while running.
void markLabel(QLabel& label, bool marked, bool top) {
  const QColor rim = style::kHighlightRim;
  const QString sheet =
      !marked
          ? QString()
          : QString(
                "QLabel { background: rgb(255, 236, 170); border: 2px solid rgb(%1, "
                "%2, %3); %4 }")
                .arg(rim.red())
                .arg(rim.green())
                .arg(rim.blue())
                .arg(top ? "border-bottom: none; padding: 2px 4px 0px 4px;" : "border-top: none;");
  if (label.styleSheet() != sheet)
    label.setStyleSheet(sheet);
}

// The core's matrices of the step without the SVD factors, which the inspector leaves to the
// CLI, annotated with what only the scene knows: the posture is the one on screen, J_e of the
// book's PRR arm is Eq. 2.14, where x-dot comes from depends on the mode, and v is the step
// along the cost's gradient (the panel's null-space method always follows a cost).
std::vector<LabelledMatrix> stepMatrices(const RedundancyProblem& problem, const RateStep& step,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& taskRate,
                                         const char* rateEquation, const char* rateNote) {
  std::vector<LabelledMatrix> shown;
  for (LabelledMatrix& matrix : methodMatrices(problem.settings, step.resolution, step.jacobian,
                                               step.extra, StepInputs{q, taskRate, step.secondary}))
    if (matrix.role != MatrixRole::Factor)
      shown.push_back(std::move(matrix));
  if (LabelledMatrix* posture = matrixByKey(shown, "q"))
    posture->note = "posture on screen";
  if (LabelledMatrix* jacobian = matrixByKey(shown, "J_e"); jacobian && problem.model.name == "PRR")
    jacobian->equation = "2.14";
  if (LabelledMatrix* rate = matrixByKey(shown, "xdot")) {
    rate->equation = rateEquation;
    rate->note = rateNote;
  }
  if (LabelledMatrix* v = matrixByKey(shown, "secondary")) {
    v->name = "v = −k∇Φ";
    v->latexName = "v = -k \\nabla \\Phi";
    v->equation = "2.21";
  }
  return shown;
}

}  // namespace

MatrixInspector::MatrixInspector(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);

  headingLabel_ = new QLabel(this);
  headingLabel_->setWordWrap(true);
  layout->addWidget(headingLabel_);

  auto* buttons = new QHBoxLayout;
  copyText_ = new QPushButton(tr("Copy as text"), this);
  copyLatex_ = new QPushButton(tr("Copy as LaTeX"), this);
  copyText_->setToolTip(tr("Puts every matrix shown on the clipboard as plain text"));
  copyLatex_->setToolTip(tr("Puts every matrix shown on the clipboard as amsmath bmatrix blocks"));
  buttons->addWidget(copyText_);
  buttons->addWidget(copyLatex_);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  matrixArea_ = new QWidget;
  matrixLayout_ = new QVBoxLayout(matrixArea_);
  matrixLayout_->setContentsMargins(2, 2, 2, 2);
  scroll_ = new QScrollArea(this);
  scroll_->setWidgetResizable(true);
  scroll_->setWidget(matrixArea_);
  layout->addWidget(scroll_, 1);

  connect(copyText_, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(plainText()); });
  connect(copyLatex_, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(latexText()); });

  refreshTimer_.setSingleShot(true);
  refreshTimer_.setInterval(kRunningRefreshMs);
  connect(&refreshTimer_, &QTimer::timeout, this, &MatrixInspector::refresh);
  connect(&document_, &SceneDocument::frameChanged, this, &MatrixInspector::documentChanged);
  connect(&document_, &SceneDocument::sceneChanged, this, &MatrixInspector::documentChanged);
  connect(&document_, &SceneDocument::trajectoryChanged, this, &MatrixInspector::documentChanged);
  connect(&document_, &SceneDocument::cursorChanged, this, [this](int) { documentChanged(); });
  connect(&document_, &SceneDocument::modeChanged, this, [this](RunMode) { documentChanged(); });
  connect(&document_, &SceneDocument::runningChanged, this, [this](bool) { documentChanged(); });

  refresh();
}

QString MatrixInspector::plainText() const {
  return heading_ + "\n\n" + QString::fromStdString(formatMatricesText(matrices_));
}

QString MatrixInspector::latexText() const {
  return "% " + heading_ + "\n" + QString::fromStdString(formatMatricesLatex(matrices_));
}

void MatrixInspector::refreshNow() {
  refreshTimer_.stop();
  refresh();
}

void MatrixInspector::setHighlightedMatrix(const QString& key) {
  highlighted_ = key;
  scrollToHighlight_ = !key.isEmpty();
  rebuildView();
}

void MatrixInspector::setRatesHidden(bool hidden) {
  if (hidden == ratesHidden_)
    return;
  ratesHidden_ = hidden;
  refresh();
}

QLabel* MatrixInspector::matrixTitle(const QString& key) const {
  for (std::size_t k = 0; k < matrices_.size(); ++k)
    if (QString::fromStdString(matrices_[k].key) == key &&
        matrixLayout_->count() > static_cast<int>(2 * k))
      return qobject_cast<QLabel*>(matrixLayout_->itemAt(2 * k)->widget());
  return nullptr;
}

void MatrixInspector::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  refreshNow();
}

void MatrixInspector::documentChanged() {
  // A hidden inspector catches up in showEvent.
  if (!isVisible())
    return;
  if (!document_.running())
    refreshNow();
  else if (!refreshTimer_.isActive())
    refreshTimer_.start();
}

Eigen::VectorXd MatrixInspector::shownTaskRate() const {
  const int m = taskDimension(document_.scenario().problem.space);
  Eigen::VectorXd rate;
  switch (document_.mode()) {
    case RunMode::Rates:
      rate = document_.taskRate();
      break;
    case RunMode::Live:
      rate = document_.lastStep().plannedVelocity;
      break;
    case RunMode::Trajectory:
      if (const auto& run = document_.trajectory(); run && run->size() > 0) {
        const int k = std::clamp(document_.cursor(), 0, run->size() - 1);
        rate = run->history.plannedVelocity().col(k);
      }
      break;
  }
  // Before the first live step there is no command yet: the arm stands still.
  return rate.size() == m ? rate : Eigen::VectorXd::Zero(m);
}

void MatrixInspector::beginShownStep() {
  const ArmModel& model = document_.scenario().problem.model;
  const Eigen::VectorXd& q = document_.posture();
  // Only wln and sns read the step; their state must not carry over from the last refresh.
  resolver_.restartSteps();
  if (!methodInfo(resolver_.settings().method).usesJointLimits || q.size() != model.dof())
    return;
  switch (document_.mode()) {
    case RunMode::Rates:
      resolver_.beginStep(model, q, 0.0);  // no step length, as `rates` has none
      return;
    case RunMode::Live: {
      // wln's W depends on the frame before (w_i = 1 once |dH/dq_i| falls), which a step
      // begun here afresh does not know: show the W and dH/dq the last frame was solved with.
      const Resolution& frame = document_.lastStep().rates.resolution;
      if (methodInfo(frame.method).reports(MethodDiagnostic::LimitWeights) && frame.ok() &&
          resolver_.settings().method == frame.method && frame.jointWeights.size() == model.dof() &&
          frame.limitGradient.size() == model.dof())
        resolver_.beginStepWithWeights(frame.jointWeights, frame.limitGradient);
      else
        resolver_.beginStep(model, q, document_.liveOptions().timeStep);
      return;
    }
    case RunMode::Trajectory:
      break;
  }
  if (const auto& run = document_.trajectory(); run && run->size() > 0)
    beginRecordedStep(resolver_, model, run->history,
                      std::clamp(document_.cursor(), 0, run->size() - 1));
  else
    resolver_.beginStep(model, q, 0.0);
}

void MatrixInspector::refresh() {
  const RedundancyProblem& problem = document_.scenario().problem;
  ResolverSettings settings = problem.settings;
  settings.keepMatrices = true;
  const Eigen::VectorXd taskRate = shownTaskRate();
  const char* modeName = "live step";
  const char* rateEquation = "";
  const char* rateNote = "commanded, K(x^d − x) limited";
  switch (document_.mode()) {
    case RunMode::Rates:
      modeName = "rates mode";
      rateNote = "given";
      break;
    case RunMode::Trajectory:
      modeName = "trajectory at the cursor";
      rateEquation = "2.69";
      rateNote = "planned";
      break;
    case RunMode::Live:
      break;
  }
  QString problemText;
  try {
    resolver_.setSettings(settings);
    if (document_.mode() == RunMode::Live) {
      beginShownStep();
      // The posture on screen is the one after the last step: its own J_e and tasks.
      resolveRates(problem, document_.obstacles(), resolver_, document_.posture(), taskRate, step_);
    } else {
      // J_e and the tasks' W_c from the session's evaluation of the instant on screen, the
      // one the status line's "active:" reads; only the method's matrices are made here.
      const RateStep& shown = document_.session().shownRates();
      step_.jacobian = shown.jacobian;
      step_.blocks = shown.blocks;
      step_.extra = shown.extra;
      step_.secondary = shown.secondary;
      beginShownStep();
      resolver_.resolve(step_.jacobian, taskRate, step_.extra, step_.secondary, step_.resolution);
    }
    matrices_ = stepMatrices(problem, step_, document_.posture(), taskRate, rateEquation, rateNote);
    if (ratesHidden_)
      matrices_.erase(std::remove_if(matrices_.begin(), matrices_.end(),
                                     [](const LabelledMatrix& matrix) {
                                       return matrix.role == MatrixRole::Rate;
                                     }),
                      matrices_.end());
    if (!step_.resolution.ok())
      problemText = QString::fromStdString(step_.resolution.message);
  } catch (const std::exception& error) {
    matrices_.clear();
    problemText = QString::fromUtf8(error.what());
  }
  heading_ = QString("%1, %2").arg(methodInfo(problem.settings.method).title).arg(modeName);
  if (!problemText.isEmpty())
    heading_ += " — " + problemText;
  rebuildView();
}

void MatrixInspector::rebuildView() {
  headingLabel_->setText("<b>" + heading_.toHtmlEscaped() + "</b>");
  // One title and one body label per matrix; reused while the count stays, which it does
  // from frame to frame.
  const int wanted = 2 * static_cast<int>(matrices_.size());
  while (matrixLayout_->count() > 0 &&
         matrixLayout_->itemAt(matrixLayout_->count() - 1)->spacerItem())
    delete matrixLayout_->takeAt(matrixLayout_->count() - 1);
  while (matrixLayout_->count() > wanted) {
    QLayoutItem* item = matrixLayout_->takeAt(matrixLayout_->count() - 1);
    delete item->widget();
    delete item;
  }
  while (matrixLayout_->count() < wanted) {
    matrixLayout_->addWidget(newMatrixTitleLabel(matrixArea_));
    matrixLayout_->addWidget(newMatrixBodyLabel(matrixArea_));
  }
  matrixLayout_->addStretch(1);
  QLabel* marked = nullptr;
  for (std::size_t k = 0; k < matrices_.size(); ++k) {
    const LabelledMatrix& matrix = matrices_[k];
    auto* titleLabel = qobject_cast<QLabel*>(matrixLayout_->itemAt(2 * k)->widget());
    auto* bodyLabel = qobject_cast<QLabel*>(matrixLayout_->itemAt(2 * k + 1)->widget());
    showMatrix(*titleLabel, *bodyLabel, matrix);
    const bool highlighted =
        !highlighted_.isEmpty() && QString::fromStdString(matrix.key) == highlighted_;
    markLabel(*titleLabel, highlighted, true);
    markLabel(*bodyLabel, highlighted, false);
    if (highlighted)
      marked = titleLabel;
  }
  // Scrolled to once when a step asks for it, not at every refresh: the class may scroll on.
  if (marked && scrollToHighlight_) {
    scrollToHighlight_ = false;
    QTimer::singleShot(0, this, [this, title = QPointer<QLabel>(marked)] {
      if (!title)
        return;
      const int bodyIndex = matrixLayout_->indexOf(title) + 1;
      if (QLayoutItem* body = matrixLayout_->itemAt(bodyIndex); body && body->widget())
        scroll_->ensureWidgetVisible(body->widget(), 10, 10);
      scroll_->ensureWidgetVisible(title, 10, 10);
    });
  }
}

}  // namespace redlab::gui
