#pragma once
/// \file
/// The method and its parameters: the method menu, one field per setting a method may read
/// (lambda, W_e, W_v, ...), the additional tasks with their weights and gains (W_c, W_0, k_q,
/// p, k, k_r), the critical-point rule and the live loop's gain. The parameter fields are built
/// from the method catalogue (settingParameters(), method_description.h): their labels, bounds,
/// defaults and tool tips, and which of them a method shows; the task rows take their labels,
/// units, ranges and tool tips from the task catalogue (task_description.h). The panel shows
/// the document's values and emits requests. The number fields never clamp: an entry outside
/// what the session's edit and the scenario format accept, or one the document refuses, stays
/// in its field framed red, a red line under the panel names the field and what it allows, and
/// the document stays as it was.

#include <QWidget>

#include <vector>

#include "document/scene_document.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/motion/live_step.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QFormLayout;

namespace redlab::gui {

class NumberField;

/// `text` with every q̇ (q and a combining dot above, which many fonts do not draw) written
/// as the app writes joint rates elsewhere: q̇ as dq/dt, a subscripted q̇_N as dq_N/dt.
QString readableRates(const QString& text);
/// The formula line the panel shows for `info`: its equations as readableRates() writes them,
/// with the paper of a method beyond the chapter after them.
QString formulaLine(const MethodInfo& info);

class SolverPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SolverPanel(const SceneDocument& document, QWidget* parent = nullptr);

  /// Shows the answer to a request: empty clears the message, else it is shown in red.
  void showResult(const QString& problem);
  QString message() const;

  // Fields, for tests.
  QComboBox* methodBox() const { return method_; }
  NumberField* lambdaField() const { return numberField(ParameterField::Lambda); }
  QLineEdit* mainWeightsField() const { return listField(ParameterField::MainWeights); }
  QLineEdit* dampingWeightsField() const { return listField(ParameterField::DampingWeights); }
  /// The field of the scalar setting kept in `field`, or nullptr when it is not a scalar.
  NumberField* numberField(ParameterField field) const;
  /// The field of the list setting kept in `field`, or nullptr when it is not a list.
  QLineEdit* listField(ParameterField field) const;
  QCheckBox* taskBox(SceneTask task) const;
  /// The recovery gain field of `task` (k_q, k_r), or nullptr when it has none.
  NumberField* recoveryGainField(SceneTask task) const;
  /// The formula line under the method menu.
  QLabel* equationsLabel() const { return equations_; }

 signals:
  void methodRequested(redlab::Method method);
  void settingsRequested(const redlab::ResolverSettings& settings);
  void taskRequested(redlab::gui::SceneTask task, bool enabled);
  void taskWeightRequested(redlab::gui::SceneTask task, double weight);
  void criticalPointRuleRequested(redlab::CriticalPointRule rule);
  void recoveryGainRequested(redlab::gui::SceneTask task, double gain);
  void costParametersRequested(double p, double stepGain);
  void liveOptionsRequested(const redlab::LiveStepOptions& options);

 private:
  void refresh();
  /// Shows `message` in the red line under the panel (empty hides it).
  void showRejection(const QString& message);
  /// Parses a weight list and requests it, or shows why not.
  void emitVectorSetting(QLineEdit* field, ParameterField parameterField);
  /// How many entries a parameter of `size` has for the scene's arm and task.
  int parameterSize(ParameterSize size) const;
  void setRowVisible(QWidget* field, bool visible);

  const SceneDocument& document_;
  bool refreshing_{false};
  QFormLayout* form_{nullptr};
  QComboBox* method_{nullptr};
  QLabel* equations_{nullptr};
  /// The number field whose request was sent last, framed red if the document refuses it.
  NumberField* lastEdited_{nullptr};
  /// The field of one setting a method may read, built from its description.
  struct ParameterRow {
    const MethodParameter* parameter{nullptr};
    NumberField* number{nullptr};  ///< For a scalar.
    QLineEdit* list{nullptr};      ///< For a list.
    QWidget* widget() const;
  };
  /// One row per entry of settingParameters(), shown when the method reads it.
  std::vector<ParameterRow> parameterRows_{};
  QCheckBox* orientation_{nullptr};
  NumberField* orientationWeight_{nullptr};
  QCheckBox* jointLimits_{nullptr};
  NumberField* w0_{nullptr};
  NumberField* limitRecoveryGain_{nullptr};
  NumberField* p_{nullptr};
  NumberField* costGain_{nullptr};
  QCheckBox* obstacles_{nullptr};
  NumberField* obstacleWeight_{nullptr};
  QComboBox* criticalPoint_{nullptr};
  NumberField* pushOutGain_{nullptr};
  NumberField* gain_{nullptr};
  NumberField* maxSpeed_{nullptr};
  QLabel* message_{nullptr};
};

}  // namespace redlab::gui
