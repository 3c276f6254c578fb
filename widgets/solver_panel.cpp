#include "solver_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include <cmath>

#include "number_list.h"

namespace redlab::gui {
namespace {

QDoubleSpinBox* makeSpin(double min, double max, double step, int decimals, const QString& unit,
                         const QString& tip) {
  auto* spin = new QDoubleSpinBox;
  spin->setRange(min, max);
  spin->setSingleStep(step);
  spin->setDecimals(decimals);
  spin->setKeyboardTracking(false);  // apply on Enter or focus loss, not per keystroke
  spin->setAccelerated(true);
  if (!unit.isEmpty())
    spin->setSuffix(" " + unit);
  spin->setToolTip(QString("%1\nAllowed: %2 to %3").arg(tip).arg(min).arg(max));
  return spin;
}

}  // namespace

SolverPanel::SolverPanel(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);

  auto* methodGroup = new QGroupBox("Method");
  form_ = new QFormLayout(methodGroup);
  method_ = new QComboBox;
  for (const MethodInfo& info : methodCatalogue())
    method_->addItem(info.title, static_cast<int>(info.method));
  method_->setToolTip("The velocity-level method of Sec. 2.2 (step 4 of Sec. 2.3)");
  form_->addRow("Method", method_);
  equations_ = new QLabel;
  equations_->setWordWrap(true);
  form_->addRow("", equations_);
  lambda_ = makeSpin(0.0, 10.0, 0.01, 4, "", "Damping factor lambda of Eq. 2.47");
  form_->addRow("λ (damping)", lambda_);
  nullSpaceLambda_ = makeSpin(0.0, 10.0, 0.01, 4, "",
                              "lambda of the damped inverse in Eq. 2.96 (0: the exact "
                              "pseudo-inverse of Eq. 2.19)");
  form_->addRow("λ (Eq. 2.96)", nullSpaceLambda_);
  mainWeights_ = new QLineEdit;
  mainWeights_->setToolTip("diag(W_e) of Eq. 2.59: one number > 0 per task coordinate");
  form_->addRow("W_e", mainWeights_);
  dampingWeights_ = new QLineEdit;
  dampingWeights_->setToolTip("diag(W_v) of Eq. 2.59: one number >= 0 per joint");
  form_->addRow("W_v", dampingWeights_);
  layout->addWidget(methodGroup);

  auto* taskGroup = new QGroupBox("Additional tasks");
  auto* tasks = new QFormLayout(taskGroup);
  orientation_ = new QCheckBox("Hold orientation φ (Eq. 2.37)");
  orientationWeight_ = makeSpin(0.0, 1e6, 1.0, 3, "", "Weight W_c of the orientation row");
  tasks->addRow(orientation_);
  tasks->addRow("   W_c", orientationWeight_);
  jointLimits_ = new QCheckBox("Joint-limit avoidance (Sec. 2.4.1)");
  jointLimits_->setToolTip(
      "Configuration control: the inequality task of Eq. 2.74-2.77.\n"
      "Null-space method: the p-norm cost of Eq. 2.88.");
  w0_ = makeSpin(0.01, 1e6, 5.0, 2, "", "W_0 of Eq. 2.74: the weight inside a buffer's inner edge");
  p_ = makeSpin(2.0, 20.0, 1.0, 1, "", "p of the p-norm cost, Eq. 2.88 (the book uses 6)");
  costGain_ = makeSpin(1e-4, 1e3, 0.1, 4, "", "Step gain k of v = -k grad Phi (Eq. 2.21)");
  tasks->addRow(jointLimits_);
  tasks->addRow("   W_0", w0_);
  tasks->addRow("   p", p_);
  tasks->addRow("   k", costGain_);
  obstacles_ = new QCheckBox("Obstacle avoidance (Sec. 2.4.2)");
  obstacleWeight_ = makeSpin(0.001, 1e7, 100.0, 1, "", "Weight W_c of each active obstacle row");
  criticalPoint_ = new QComboBox;
  criticalPoint_->addItem("Clamp to the link", static_cast<int>(CriticalPointRule::ClampToLink));
  criticalPoint_->addItem("Infinite line (book, E7)",
                          static_cast<int>(CriticalPointRule::InfiniteLine));
  criticalPoint_->setToolTip(
      "Where the critical point of Eq. 2.100 may lie: on the link "
      "segment, or anywhere on its line as the book computes it");
  recoveryGain_ = makeSpin(0.0, 50.0, 0.5, 2, "1/s",
                           "Push-out gain k_r: a link inside a surface of influence is pushed "
                           "out at d-dot = k_r (r_o - d).\n0 is the book's task (Eq. 2.106), "
                           "which only stops the approach.");
  tasks->addRow(obstacles_);
  tasks->addRow("   W_c", obstacleWeight_);
  tasks->addRow("   Push-out k_r", recoveryGain_);
  tasks->addRow("   Critical point", criticalPoint_);
  layout->addWidget(taskGroup);

  auto* liveGroup = new QGroupBox("Live loop");
  auto* live = new QFormLayout(liveGroup);
  gain_ = makeSpin(0.1, 50.0, 0.5, 2, "1/s", "Gain K of x-dot = K (x^d - x)");
  maxSpeed_ = makeSpin(0.01, 10.0, 0.1, 2, "m/s", "Largest commanded end-effector speed");
  live->addRow("Gain K", gain_);
  live->addRow("Max speed", maxSpeed_);
  layout->addWidget(liveGroup);

  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet("QLabel { color: #b03000; font-weight: bold; }");
  message_->hide();
  layout->addWidget(message_);
  layout->addStretch(1);

  connect(method_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    emit methodRequested(static_cast<Method>(method_->itemData(index).toInt()));
  });
  for (QDoubleSpinBox* spin : {lambda_, nullSpaceLambda_})
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
      if (!refreshing_)
        emitSettings();
    });
  connect(mainWeights_, &QLineEdit::editingFinished, this, [this] {
    emitVectorSetting(mainWeights_, "W_e", taskDimension(document_.scenario().problem.space), true);
  });
  connect(dampingWeights_, &QLineEdit::editingFinished, this,
          [this] { emitVectorSetting(dampingWeights_, "W_v", document_.model().dof(), false); });
  const auto connectTask = [this](QCheckBox* box, SceneTask task) {
    connect(box, &QCheckBox::toggled, this, [this, task](bool on) {
      if (!refreshing_)
        emit taskRequested(task, on);
    });
  };
  connectTask(orientation_, SceneTask::Orientation);
  connectTask(jointLimits_, SceneTask::JointLimits);
  connectTask(obstacles_, SceneTask::Obstacles);
  const auto connectWeight = [this](QDoubleSpinBox* spin, SceneTask task) {
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, task](double v) {
      if (!refreshing_)
        emit taskWeightRequested(task, v);
    });
  };
  connectWeight(orientationWeight_, SceneTask::Orientation);
  connectWeight(w0_, SceneTask::JointLimits);
  connectWeight(obstacleWeight_, SceneTask::Obstacles);
  for (QDoubleSpinBox* spin : {p_, costGain_})
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
      if (!refreshing_)
        emit costParametersRequested(p_->value(), costGain_->value());
    });
  connect(recoveryGain_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    if (!refreshing_)
      emit recoveryGainRequested(v);
  });
  connect(criticalPoint_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    emit criticalPointRuleRequested(
        static_cast<CriticalPointRule>(criticalPoint_->itemData(index).toInt()));
  });
  for (QDoubleSpinBox* spin : {gain_, maxSpeed_})
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
      if (refreshing_)
        return;
      LiveStepOptions options = document_.liveOptions();
      options.gain = gain_->value();
      options.maxSpeed = maxSpeed_->value();
      emit liveOptionsRequested(options);
    });

  connect(&document_, &SceneDocument::sceneChanged, this, &SolverPanel::refresh);
  refresh();
}

QCheckBox* SolverPanel::taskBox(SceneTask task) const {
  switch (task) {
    case SceneTask::Orientation:
      return orientation_;
    case SceneTask::JointLimits:
      return jointLimits_;
    case SceneTask::Obstacles:
      return obstacles_;
  }
  return nullptr;
}

void SolverPanel::showResult(const QString& problem) {
  message_->setText(problem);
  message_->setVisible(!problem.isEmpty());
  if (problem.isEmpty())
    refresh();  // show the document's values again
}

QString SolverPanel::message() const {
  return message_->isVisible() ? message_->text() : QString();
}

void SolverPanel::setRowVisible(QWidget* field, bool visible) {
  field->setVisible(visible);
  if (QWidget* label = form_->labelForField(field))
    label->setVisible(visible);
}

void SolverPanel::refresh() {
  refreshing_ = true;
  const ResolverSettings& settings = document_.settings();
  const Method method = settings.method;
  method_->setCurrentIndex(method_->findData(static_cast<int>(method)));
  lambda_->setValue(settings.lambda);
  nullSpaceLambda_->setValue(settings.nullSpaceLambda);
  setRowVisible(lambda_, method == Method::DampedLeastSquares);
  setRowVisible(nullSpaceLambda_, method == Method::NullSpace);
  const bool config = method == Method::ConfigurationControl;
  setRowVisible(mainWeights_, config);
  setRowVisible(dampingWeights_, config);
  const int m = taskDimension(document_.scenario().problem.space);
  const int n = document_.model().dof();
  mainWeights_->setText(formatNumberList(
      settings.mainWeights.size() == m ? settings.mainWeights : Eigen::VectorXd::Ones(m)));
  dampingWeights_->setText(formatNumberList(settings.dampingWeights.size() == n
                                                ? settings.dampingWeights
                                                : Eigen::VectorXd::Constant(n, 0.1)));
  mainWeights_->setStyleSheet({});
  dampingWeights_->setStyleSheet({});

  orientation_->setChecked(document_.taskEnabled(SceneTask::Orientation));
  orientationWeight_->setValue(document_.taskWeight(SceneTask::Orientation));
  jointLimits_->setChecked(document_.taskEnabled(SceneTask::JointLimits));
  w0_->setValue(document_.taskWeight(SceneTask::JointLimits));
  const bool nullSpace = method == Method::NullSpace;
  w0_->setEnabled(!nullSpace);
  p_->setEnabled(nullSpace);
  costGain_->setEnabled(nullSpace);
  if (const auto& cost = document_.scenario().cost) {
    p_->setValue(cost->type == ScenarioCost::Type::PNorm ? cost->p : 2.0);
    costGain_->setValue(cost->stepGain);
  } else {
    p_->setValue(6.0);  // the book's p (Eq. 2.88)
    costGain_->setValue(1.0);
  }
  obstacles_->setChecked(document_.taskEnabled(SceneTask::Obstacles));
  obstacleWeight_->setValue(document_.taskWeight(SceneTask::Obstacles));
  recoveryGain_->setValue(document_.recoveryGain());
  criticalPoint_->setCurrentIndex(
      criticalPoint_->findData(static_cast<int>(document_.criticalPointRule())));
  const bool usesTasks = method == Method::ConfigurationControl || method == Method::Augmented;
  const bool anyTask = !document_.scenario().tasks.empty();
  const QString note = usesTasks || nullSpace || !anyTask
                           ? QString()
                           : QString(
                                 "\n%1 does not use additional tasks: "
                                 "they are only evaluated.")
                                 .arg(methodInfo(method).title);
  equations_->setText(QString("%1%2").arg(methodInfo(method).equations).arg(note));
  gain_->setValue(document_.liveOptions().gain);
  maxSpeed_->setValue(document_.liveOptions().maxSpeed);
  refreshing_ = false;
}

void SolverPanel::emitSettings() {
  ResolverSettings settings = document_.settings();
  settings.lambda = lambda_->value();
  settings.nullSpaceLambda = nullSpaceLambda_->value();
  emit settingsRequested(settings);
}

void SolverPanel::emitVectorSetting(QLineEdit* field, const char* name, int size,
                                    bool strictlyPositive) {
  if (refreshing_)
    return;
  const NumberListParse parsed = parseNumberList(field->text(), size, strictlyPositive);
  if (!parsed.problem.isEmpty()) {
    field->setStyleSheet("QLineEdit { border: 2px solid #d55e00; }");
    showResult(QString("%1: %2").arg(name, parsed.problem));
    return;
  }
  field->setStyleSheet({});
  ResolverSettings settings = document_.settings();
  if (field == mainWeights_)
    settings.mainWeights = parsed.values;
  else
    settings.dampingWeights = parsed.values;
  emit settingsRequested(settings);
}

}  // namespace redlab::gui
