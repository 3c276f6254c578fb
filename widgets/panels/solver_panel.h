#pragma once
/// \file
/// The method and its parameters: the method menu, lambda, W_e, W_v, the additional tasks
/// with their weights (W_c, W_0, p, k), the critical-point rule and the live loop's gain. Which
/// parameter fields show, their defaults, bounds and tool tips come from the method
/// descriptions (method_description.h). The panel shows the document's values and emits
/// requests. The number fields never clamp: an entry outside what the session's edit and the
/// scenario format accept, or one the document refuses, stays in its field framed red, a red
/// line under the panel names the field and what it allows, and the document stays as it was.

#include <QWidget>

#include <utility>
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
  NumberField* lambdaField() const { return lambda_; }
  QLineEdit* mainWeightsField() const { return mainWeights_; }
  QLineEdit* dampingWeightsField() const { return dampingWeights_; }
  QCheckBox* taskBox(SceneTask task) const;
  /// The formula line under the method menu.
  QLabel* equationsLabel() const { return equations_; }

 signals:
  void methodRequested(redlab::Method method);
  void settingsRequested(const redlab::ResolverSettings& settings);
  void taskRequested(redlab::gui::SceneTask task, bool enabled);
  void taskWeightRequested(redlab::gui::SceneTask task, double weight);
  void criticalPointRuleRequested(redlab::CriticalPointRule rule);
  void recoveryGainRequested(double gain);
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
  NumberField* lambda_{nullptr};
  NumberField* nullSpaceLambda_{nullptr};
  QLineEdit* mainWeights_{nullptr};
  QLineEdit* dampingWeights_{nullptr};
  // The parameters of the methods beyond chapter 2.
  NumberField* priorityLambda_{nullptr};
  NumberField* gammaMax_{nullptr};
  QLineEdit* rateBounds_{nullptr};
  /// The field of each method parameter, shown when the method's description reads it.
  std::vector<std::pair<ParameterField, QWidget*>> parameterFields_{};
  QCheckBox* orientation_{nullptr};
  NumberField* orientationWeight_{nullptr};
  QCheckBox* jointLimits_{nullptr};
  NumberField* w0_{nullptr};
  NumberField* p_{nullptr};
  NumberField* costGain_{nullptr};
  QCheckBox* obstacles_{nullptr};
  NumberField* obstacleWeight_{nullptr};
  QComboBox* criticalPoint_{nullptr};
  NumberField* recoveryGain_{nullptr};
  NumberField* gain_{nullptr};
  NumberField* maxSpeed_{nullptr};
  QLabel* message_{nullptr};
};

}  // namespace redlab::gui
