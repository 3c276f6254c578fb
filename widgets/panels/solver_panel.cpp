#include "panels/solver_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QVBoxLayout>

#include <stdexcept>

#include "controls/number_field.h"
#include "controls/number_list.h"
#include "redlab/methods/task_description.h"

namespace redlab::gui {
namespace {

// A field that accepts what the session's edit (and so the scenario format) accepts; it
// applies on Enter or focus loss, and reports an entry outside `range` instead of clamping it.
NumberField* makeField(const QString& name, const NumberRange& range, double step,
                       const QString& unit, const QString& tip) {
  auto* field = new NumberField(name, range, unit);
  field->setSingleStep(step);
  field->setToolTip(QString("%1\n%2").arg(tip, field->rangeMessage()));
  return field;
}

// The parameter kept in `field`, as the catalogue first describes it; the methods that share
// a field agree on it.
const MethodParameter& describedParameter(ParameterField field) {
  if (const MethodParameter* parameter = catalogueParameter(field))
    return *parameter;
  throw std::logic_error("no method reads this parameter");
}

// The values a bound allows, with no upper end: the scenario format has none either.
NumberRange boundRange(ValueBound bound) {
  switch (bound) {
    case ValueBound::NonNegative:
      return atLeast(0.0);
    case ValueBound::Positive:
      return atLeast(0.0, /*open=*/true);
    case ValueBound::Any:
      break;
  }
  return NumberRange{};
}

// The list a field shows: the settings' value, or the described default of every entry.
Eigen::VectorXd shownList(const Eigen::VectorXd& values, int size, ParameterField field) {
  return values.size() == size
             ? values
             : Eigen::VectorXd::Constant(size, describedParameter(field).defaultValue);
}

}  // namespace

QString readableRates(const QString& text) {
  // The subscript, when there is one, stays on q: q̇_N is the rate of q_N.
  static const QRegularExpression dotted(QString::fromUtf8("q\\x{0307}(_[A-Za-z0-9]+)?"));
  QString readable = text;
  return readable.replace(dotted, "dq\\1/dt");
}

QString formulaLine(const MethodInfo& info) {
  const QString equations = readableRates(QString::fromUtf8(info.equations));
  if (info.reference[0] == '\0')
    return equations;
  return QString("%1 (%2)").arg(equations, QString::fromUtf8(info.reference));
}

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
  // One field per setting a method may read; refresh() shows those the method reads.
  for (const MethodParameter* parameter : settingParameters()) {
    ParameterRow row;
    row.parameter = parameter;
    const QString label = QString::fromUtf8(parameter->formLabel);
    if (parameter->size == ParameterSize::Scalar) {
      row.number = makeField(label, boundRange(parameter->bound), 0.01, "", parameter->help);
    } else {
      row.list = new QLineEdit;
      row.list->setToolTip(parameter->help);
    }
    form_->addRow(label, row.widget());
    parameterRows_.push_back(row);
  }
  layout->addWidget(methodGroup);

  auto* taskGroup = new QGroupBox("Additional tasks");
  auto* tasks = new QFormLayout(taskGroup);
  const NumberRange positive = atLeast(0.0, /*open=*/true);
  const auto taskSwitch = [](TaskType type) {
    return new QCheckBox(QString::fromUtf8(taskDescription(type).formLabel));
  };
  // A task's field, described by the task catalogue; `step` is how far Up and Down move it.
  const auto taskField = [](TaskType type, TaskField field, double step) {
    const TaskParameter& parameter = taskParameter(type, field);
    return makeField(QString::fromUtf8(parameter.formLabel), boundRange(parameter.formBound), step,
                     QString::fromUtf8(parameter.unit), QString::fromUtf8(parameter.help));
  };
  const auto addTaskRow = [tasks](TaskType type, TaskField field, QWidget* widget) {
    tasks->addRow(QString("   %1").arg(QString::fromUtf8(taskParameter(type, field).rowLabel)),
                  widget);
  };
  orientation_ = taskSwitch(TaskType::Orientation);
  orientationWeight_ = taskField(TaskType::Orientation, TaskField::Weight, 1.0);
  tasks->addRow(orientation_);
  addTaskRow(TaskType::Orientation, TaskField::Weight, orientationWeight_);
  jointLimits_ = taskSwitch(TaskType::JointLimits);
  jointLimits_->setToolTip(
      "Configuration control: the inequality task of Eq. 2.74-2.77.\n"
      "Null-space method: the p-norm cost of Eq. 2.88.");
  w0_ = taskField(TaskType::JointLimits, TaskField::W0, 5.0);
  limitRecoveryGain_ = taskField(TaskType::JointLimits, TaskField::RecoveryGain, 0.5);
  p_ = makeField("p", between(2.0, kMaxCostNormOrder), 1.0, "",
                 "p of the p-norm cost, Eq. 2.88 (the book uses 6)");
  costGain_ = makeField("k", positive, 0.1, "", "Step gain k of v = -k grad Phi (Eq. 2.21)");
  tasks->addRow(jointLimits_);
  addTaskRow(TaskType::JointLimits, TaskField::W0, w0_);
  addTaskRow(TaskType::JointLimits, TaskField::RecoveryGain, limitRecoveryGain_);
  tasks->addRow("   p", p_);
  tasks->addRow("   k", costGain_);
  obstacles_ = taskSwitch(TaskType::Obstacles);
  obstacleWeight_ = taskField(TaskType::Obstacles, TaskField::Weight, 100.0);
  const TaskParameter& rule = taskParameter(TaskType::Obstacles, TaskField::CriticalPoint);
  criticalPoint_ = new QComboBox;
  for (const TaskChoice& choice : rule.choices)
    criticalPoint_->addItem(QString::fromUtf8(choice.label), choice.value);
  criticalPoint_->setToolTip(QString::fromUtf8(rule.help));
  pushOutGain_ = taskField(TaskType::Obstacles, TaskField::RecoveryGain, 0.5);
  tasks->addRow(obstacles_);
  addTaskRow(TaskType::Obstacles, TaskField::Weight, obstacleWeight_);
  addTaskRow(TaskType::Obstacles, TaskField::RecoveryGain, pushOutGain_);
  addTaskRow(TaskType::Obstacles, TaskField::CriticalPoint, criticalPoint_);
  layout->addWidget(taskGroup);

  auto* liveGroup = new QGroupBox("Live loop");
  auto* live = new QFormLayout(liveGroup);
  gain_ = makeField("K", positive, 0.5, "1/s", "Gain K of x-dot = K (x^d - x)");
  maxSpeed_ = makeField("Max speed", positive, 0.1, "m/s", "Largest commanded end-effector speed");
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
    lastEdited_ = nullptr;
    emit methodRequested(static_cast<Method>(method_->itemData(index).toInt()));
  });
  // Each number field: an entry it refuses is reported here; one it takes is requested, and
  // remembered so that a refusal by the document frames it red.
  const auto connectField = [this](NumberField* field, auto request) {
    connect(field, &NumberField::entryRejected, this, &SolverPanel::showRejection);
    connect(field, &NumberField::valueEdited, this, [this, field, request](double value) {
      if (refreshing_)
        return;
      lastEdited_ = field;
      request(value);
    });
  };
  for (const ParameterRow& row : parameterRows_) {
    const ParameterField field = row.parameter->field;
    if (row.number) {
      connectField(row.number, [this, field](double value) {
        ResolverSettings settings = document_.settings();
        setScalarParameter(settings, field, value);
        emit settingsRequested(settings);
      });
    } else {
      QLineEdit* list = row.list;
      connect(list, &QLineEdit::editingFinished, this,
              [this, list, field] { emitVectorSetting(list, field); });
    }
  }
  const auto connectTask = [this](QCheckBox* box, SceneTask task) {
    connect(box, &QCheckBox::toggled, this, [this, task](bool on) {
      lastEdited_ = nullptr;
      if (!refreshing_)
        emit taskRequested(task, on);
    });
  };
  connectTask(orientation_, SceneTask::Orientation);
  connectTask(jointLimits_, SceneTask::JointLimits);
  connectTask(obstacles_, SceneTask::Obstacles);
  const auto connectWeight = [this, connectField](NumberField* field, SceneTask task) {
    connectField(field, [this, task](double value) { emit taskWeightRequested(task, value); });
  };
  connectWeight(orientationWeight_, SceneTask::Orientation);
  connectWeight(w0_, SceneTask::JointLimits);
  connectWeight(obstacleWeight_, SceneTask::Obstacles);
  connectField(p_,
               [this](double value) { emit costParametersRequested(value, costGain_->value()); });
  connectField(costGain_,
               [this](double value) { emit costParametersRequested(p_->value(), value); });
  const auto connectRecoveryGain = [this, connectField](NumberField* field, SceneTask task) {
    connectField(field, [this, task](double value) { emit recoveryGainRequested(task, value); });
  };
  connectRecoveryGain(limitRecoveryGain_, SceneTask::JointLimits);
  connectRecoveryGain(pushOutGain_, SceneTask::Obstacles);
  connect(criticalPoint_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    lastEdited_ = nullptr;
    emit criticalPointRuleRequested(
        static_cast<CriticalPointRule>(criticalPoint_->itemData(index).toInt()));
  });
  connectField(gain_, [this](double value) {
    LiveStepOptions options = document_.liveOptions();
    options.gain = value;
    emit liveOptionsRequested(options);
  });
  connectField(maxSpeed_, [this](double value) {
    LiveStepOptions options = document_.liveOptions();
    options.maxSpeed = value;
    emit liveOptionsRequested(options);
  });

  connect(&document_, &SceneDocument::sceneChanged, this, &SolverPanel::refresh);
  refresh();
}

QWidget* SolverPanel::ParameterRow::widget() const {
  return number ? static_cast<QWidget*>(number) : list;
}

NumberField* SolverPanel::numberField(ParameterField field) const {
  for (const ParameterRow& row : parameterRows_)
    if (row.parameter->field == field)
      return row.number;
  return nullptr;
}

QLineEdit* SolverPanel::listField(ParameterField field) const {
  for (const ParameterRow& row : parameterRows_)
    if (row.parameter->field == field)
      return row.list;
  return nullptr;
}

NumberField* SolverPanel::recoveryGainField(SceneTask task) const {
  switch (task) {
    case SceneTask::Orientation:
      return nullptr;
    case SceneTask::JointLimits:
      return limitRecoveryGain_;
    case SceneTask::Obstacles:
      return pushOutGain_;
  }
  return nullptr;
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
  if (!problem.isEmpty() && lastEdited_ != nullptr)
    lastEdited_->showRefused();  // the entry stays, red; the value in effect is the document's
  lastEdited_ = nullptr;
  if (problem.isEmpty()) {
    // The request was taken: entries refused before are no longer the question.
    for (NumberField* field : findChildren<NumberField*>())
      if (field->showsRefusedEntry())
        field->discardEntry();
  }
  showRejection(problem);
  if (problem.isEmpty())
    refresh();  // show the document's values again
}

void SolverPanel::showRejection(const QString& message) {
  message_->setText(message);
  message_->setVisible(!message.isEmpty());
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
  const MethodInfo& info = methodInfo(method);
  method_->setCurrentIndex(method_->findData(static_cast<int>(method)));
  for (const ParameterRow& row : parameterRows_) {
    const MethodParameter& parameter = *row.parameter;
    if (row.number) {
      row.number->setValue(scalarParameter(settings, parameter.field));
    } else {
      row.list->setText(
          formatNumberList(shownList(listParameter(settings, parameter.field),
                                     parameterSize(parameter.size), parameter.field)));
      row.list->setStyleSheet({});
    }
    setRowVisible(row.widget(), info.reads(parameter.field));
  }

  orientation_->setChecked(document_.taskEnabled(SceneTask::Orientation));
  orientationWeight_->setValue(document_.taskWeight(SceneTask::Orientation));
  jointLimits_->setChecked(document_.taskEnabled(SceneTask::JointLimits));
  w0_->setValue(document_.taskWeight(SceneTask::JointLimits));
  limitRecoveryGain_->setValue(document_.recoveryGain(SceneTask::JointLimits));
  // A method that follows a cost avoids the joint limits by the p-norm cost (Eq. 2.88), the
  // others by the weighted task of Eq. 2.74-2.77.
  const bool followsCost = info.usesSecondaryVector;
  w0_->setEnabled(!followsCost);
  limitRecoveryGain_->setEnabled(!followsCost);
  p_->setEnabled(followsCost);
  costGain_->setEnabled(followsCost);
  if (const auto& cost = document_.scenario().cost) {
    p_->setValue(cost->type == ScenarioCost::Type::PNorm ? cost->p : 2.0);
    costGain_->setValue(cost->stepGain);
  } else {
    p_->setValue(6.0);  // the book's p (Eq. 2.88)
    costGain_->setValue(1.0);
  }
  obstacles_->setChecked(document_.taskEnabled(SceneTask::Obstacles));
  obstacleWeight_->setValue(document_.taskWeight(SceneTask::Obstacles));
  pushOutGain_->setValue(document_.recoveryGain(SceneTask::Obstacles));
  criticalPoint_->setCurrentIndex(
      criticalPoint_->findData(static_cast<int>(document_.criticalPointRule())));
  const bool anyTask = !document_.scenario().tasks.empty();
  const QString note = info.usesTasks || followsCost || !anyTask
                           ? QString()
                           : QString(
                                 "\n%1 does not use additional tasks: "
                                 "they are only evaluated.")
                                 .arg(info.title);
  equations_->setText(formulaLine(info) + note);
  gain_->setValue(document_.liveOptions().gain);
  maxSpeed_->setValue(document_.liveOptions().maxSpeed);
  refreshing_ = false;
}

int SolverPanel::parameterSize(ParameterSize size) const {
  switch (size) {
    case ParameterSize::Scalar:
      return 1;
    case ParameterSize::PerTaskCoordinate:
      return taskDimension(document_.scenario().problem.space);
    case ParameterSize::PerJoint:
      return document_.model().dof();
    case ParameterSize::PerTaskRow:
      break;
  }
  throw std::logic_error("the panel has no field for a list per task row");
}

void SolverPanel::emitVectorSetting(QLineEdit* field, ParameterField parameterField) {
  if (refreshing_)
    return;
  lastEdited_ = nullptr;
  const MethodParameter& parameter = describedParameter(parameterField);
  const NumberListParse parsed = parseNumberList(field->text(), parameterSize(parameter.size),
                                                 parameter.bound == ValueBound::Positive);
  if (!parsed.problem.isEmpty()) {
    field->setStyleSheet("QLineEdit { border: 2px solid #d55e00; }");
    showResult(
        QString("%1: %2").arg(readableRates(QString::fromUtf8(parameter.label)), parsed.problem));
    return;
  }
  field->setStyleSheet({});
  ResolverSettings settings = document_.settings();
  listParameter(settings, parameterField) = parsed.values;
  emit settingsRequested(settings);
}

}  // namespace redlab::gui
