#include "matrix_inspector.h"

#include <QApplication>
#include <QClipboard>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QShowEvent>
#include <QVBoxLayout>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "redlab/jacobian_analysis.h"
#include "redlab/kinematics.h"

namespace redlab::gui {
namespace {

constexpr int kMatrixFontPoints = 12;
constexpr int kTitleFontPoints = 11;

// "Eq. 2.15-2.17" of the method catalogue without its "Eq. " prefix, for a \tag.
std::string methodEquations(Method method) {
  std::string equations = methodInfo(method).equations;
  const std::string prefix = "Eq. ";
  if (equations.rfind(prefix, 0) == 0)
    equations.erase(0, prefix.size());
  return equations;
}

LabelledMatrix labelled(std::string name, std::string latexName, std::string equation,
                        Eigen::MatrixXd value, std::string note = {}) {
  return LabelledMatrix{std::move(name), std::move(latexName), std::move(equation), std::move(note),
                        std::move(value)};
}

// The method's inverse and the matrices that come with it, named as in the book.
void appendInverse(const ResolverSettings& settings, const Resolution& resolution,
                   std::vector<LabelledMatrix>& out) {
  const Eigen::MatrixXd& inverse = resolution.inverse;
  switch (settings.method) {
    case Method::PseudoInverse:
      out.push_back(labelled("J_e⁺", "J_e^{+}", "2.16-2.17", inverse, "by the SVD"));
      break;
    case Method::RowRank:
      out.push_back(labelled("J_e⁺ = J_eᵀ(J_e J_eᵀ)⁻¹", "J_e^{+} = J_e^T (J_e J_e^T)^{-1}", "2.18",
                             inverse, inverse.size() == 0 ? "J_e J_eᵀ is singular" : ""));
      break;
    case Method::NullSpace:
      if (settings.nullSpaceLambda > 0.0)
        out.push_back(labelled("J_λ⁺ = (J_eᵀJ_e + λ²I)⁻¹J_eᵀ",
                               "J_\\lambda^{+} = (J_e^T J_e + \\lambda^2 I)^{-1} J_e^T", "2.96",
                               inverse, "damped"));
      else
        out.push_back(labelled("J_e⁺", "J_e^{+}", "2.16", inverse));
      break;
    case Method::Augmented:
      out.push_back(labelled("J_a = [J_e; J_c]", "J_a", "2.35", resolution.augmented));
      out.push_back(labelled("J_a⁻¹", "J_a^{-1}", "2.36", inverse,
                             inverse.size() == 0 ? "J_a is singular" : ""));
      break;
    case Method::DampedLeastSquares:
      out.push_back(labelled("J_λ⁺ = (J_eᵀJ_e + λ²I)⁻¹J_eᵀ",
                             "J_\\lambda^{+} = (J_e^T J_e + \\lambda^2 I)^{-1} J_e^T", "2.47",
                             inverse, "damped"));
      break;
    case Method::ConfigurationControl:
      out.push_back(labelled("J_eᵀW_eJ_e + J_cᵀW_cJ_c + W_v", "J_e^T W_e J_e + J_c^T W_c J_c + W_v",
                             "2.59", resolution.normalMatrix));
      out.push_back(labelled("(J_eᵀW_eJ_e + J_cᵀW_cJ_c + W_v)⁻¹",
                             "(J_e^T W_e J_e + J_c^T W_c J_c + W_v)^{-1}", "2.59", inverse));
      break;
  }
}

// I - J^+ J with the method's own J^+ where it has one (for the damped null-space method that
// is the projector it applies), else with the exact pseudo-inverse of Eq. 2.16.
void appendProjector(const ResolverSettings& settings, const Eigen::MatrixXd& jacobian,
                     const Resolution& resolution, std::vector<LabelledMatrix>& out) {
  const Eigen::Index n = jacobian.cols();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const bool ownPseudoInverse =
      (settings.method == Method::PseudoInverse || settings.method == Method::RowRank) &&
      resolution.inverse.rows() == n;
  if (settings.method == Method::NullSpace && resolution.projector.rows() == n) {
    const bool damped = settings.nullSpaceLambda > 0.0;
    out.push_back(labelled(damped ? "I − J_λ⁺J_e" : "I − J_e⁺J_e",
                           damped ? "I - J_\\lambda^{+} J_e" : "I - J_e^{+} J_e", "2.20",
                           resolution.projector, damped ? "damped" : ""));
  } else if (ownPseudoInverse) {
    out.push_back(labelled("I − J_e⁺J_e", "I - J_e^{+} J_e", "2.20",
                           identity - resolution.inverse * jacobian));
  } else {
    const Eigen::MatrixXd exact = pseudoInverseFromAnalysis(analyzeJacobian(jacobian));
    out.push_back(labelled("I − J_e⁺J_e", "I - J_e^{+} J_e", "2.20", identity - exact * jacobian,
                           "with the exact J_e⁺ of Eq. 2.16"));
  }
}

// diag(W_e), diag(W_c), diag(W_v) of configuration control, as rows.
void appendWeights(const ResolverSettings& settings, const RateStep& step,
                   std::vector<LabelledMatrix>& out) {
  const Eigen::MatrixXd& jacobian = step.jacobian;
  const Eigen::VectorXd mainWeights = settings.mainWeights.size() == jacobian.rows()
                                          ? settings.mainWeights
                                          : Eigen::VectorXd::Ones(jacobian.rows());
  out.push_back(
      labelled("diag(W_e)", "\\operatorname{diag}(W_e)", "2.55", mainWeights.transpose()));
  if (step.extra.rows() > 0)
    out.push_back(labelled("diag(W_c)", "\\operatorname{diag}(W_c)", "2.56",
                           step.extra.weights.transpose(), "0: inactive row"));
  // W_v is read back from the core's own matrix of Eq. 2.59, so that the default damping the
  // solver applies to empty settings is shown as the solver applied it.
  const Eigen::MatrixXd& normal = step.resolution.normalMatrix;
  if (normal.rows() == jacobian.cols() && normal.cols() == jacobian.cols()) {
    Eigen::MatrixXd known = jacobian.transpose() * mainWeights.asDiagonal() * jacobian;
    if (step.extra.rows() > 0)
      known +=
          step.extra.jacobian.transpose() * step.extra.weights.asDiagonal() * step.extra.jacobian;
    out.push_back(labelled("diag(W_v)", "\\operatorname{diag}(W_v)", "2.59",
                           (normal - known).diagonal().transpose()));
  }
}

std::vector<LabelledMatrix> stepMatrices(const RedundancyProblem& problem, const RateStep& step,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& taskRate,
                                         const char* rateEquation, const char* rateNote) {
  const ResolverSettings& settings = problem.settings;
  const Resolution& resolution = step.resolution;
  const bool prr = problem.model.name == "PRR";
  std::vector<LabelledMatrix> out;
  out.push_back(labelled("q", "q", "", q, "posture on screen"));
  out.push_back(labelled("J_e", "J_e", prr ? "2.14" : "2.2", step.jacobian));
  appendInverse(settings, resolution, out);
  appendProjector(settings, step.jacobian, resolution, out);
  const bool configuration = settings.method == Method::ConfigurationControl;
  const char* taskEquation = configuration ? "2.56" : "2.33";
  if (step.extra.rows() > 0)
    out.push_back(labelled("J_c", "J_c", taskEquation, step.extra.jacobian, "stacked tasks"));
  if (configuration)
    appendWeights(settings, step, out);
  out.push_back(labelled("ẋ", "\\dot{x}", rateEquation, taskRate, rateNote));
  if (step.extra.rows() > 0)
    out.push_back(labelled("ż_d", "\\dot{z}_d", taskEquation, step.extra.desiredRate));
  if (settings.method == Method::NullSpace) {
    if (step.secondary.size() > 0)
      out.push_back(labelled("v = −k∇Φ", "v = -k \\nabla \\Phi", "2.21", step.secondary));
    // With lambda > 0 both parts use the damped inverse (Eq. 2.94-2.97).
    const bool damped = settings.nullSpaceLambda > 0.0;
    out.push_back(labelled(damped ? "J_λ⁺ẋ" : "J_e⁺ẋ",
                           damped ? "J_\\lambda^{+} \\dot{x}" : "J_e^{+} \\dot{x}",
                           damped ? "2.94-2.97" : "2.15", resolution.particularRate, "particular"));
    out.push_back(labelled(damped ? "(I − J_λ⁺J_e)v" : "(I − J_e⁺J_e)v",
                           damped ? "(I - J_\\lambda^{+} J_e) v" : "(I - J_e^{+} J_e) v",
                           damped ? "2.94-2.97" : "2.20", resolution.homogeneousRate,
                           "homogeneous"));
  }
  out.push_back(labelled("q̇", "\\dot{q}", methodEquations(settings.method), resolution.jointRates,
                         resolution.ok() ? "" : "method failed: zeros"));
  return out;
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
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setWidget(matrixArea_);
  layout->addWidget(scroll, 1);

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
        rate = run->history.plannedVelocity.col(k);
      }
      break;
  }
  // Before the first live step there is no command yet: the arm stands still.
  return rate.size() == m ? rate : Eigen::VectorXd::Zero(m);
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
    resolveRates(problem, resolver_, document_.posture(), taskRate, step_);
    matrices_ = stepMatrices(problem, step_, document_.posture(), taskRate, rateEquation, rateNote);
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
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  mono.setPointSize(kMatrixFontPoints);
  while (matrixLayout_->count() < wanted) {
    auto* title = new QLabel(matrixArea_);
    QFont titleFont = title->font();
    titleFont.setPointSize(kTitleFontPoints);
    title->setFont(titleFont);
    title->setWordWrap(true);
    auto* body = new QLabel(matrixArea_);
    body->setFont(mono);
    body->setTextInteractionFlags(Qt::TextSelectableByMouse);
    body->setContentsMargins(12, 0, 0, 8);
    matrixLayout_->addWidget(title);
    matrixLayout_->addWidget(body);
  }
  matrixLayout_->addStretch(1);
  for (std::size_t k = 0; k < matrices_.size(); ++k) {
    const LabelledMatrix& matrix = matrices_[k];
    QString title = "<b>" + QString::fromStdString(matrix.name).toHtmlEscaped() + "</b>";
    if (!matrix.equation.empty())
      title += QString("&nbsp;&nbsp;(Eq. %1)").arg(QString::fromStdString(matrix.equation));
    if (!matrix.note.empty())
      title += " <i>" + QString::fromStdString(matrix.note).toHtmlEscaped() + "</i>";
    auto* titleLabel = qobject_cast<QLabel*>(matrixLayout_->itemAt(2 * k)->widget());
    auto* bodyLabel = qobject_cast<QLabel*>(matrixLayout_->itemAt(2 * k + 1)->widget());
    titleLabel->setText(title);
    bodyLabel->setText(QString::fromStdString(formatMatrixBody(matrix.value)));
  }
}

}  // namespace redlab::gui
