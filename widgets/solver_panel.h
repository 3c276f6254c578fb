#pragma once
/// \file
/// The method and its parameters: the method menu, lambda, W_e, W_v, the additional tasks
/// with their weights (W_c, W_0, p, k), the critical-point rule and the live loop's gain. Which
/// parameter fields show, their defaults, bounds and tool tips come from the method
/// descriptions (method_description.h). The panel shows the document's values and emits
/// requests; values the document refuses are reported inline, next to the fields, and the
/// document stays as it was.

#include <QWidget>

#include <utility>
#include <vector>

#include "redlab/live_step.h"
#include "redlab/velocity_resolver.h"
#include "scene_document.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QFormLayout;

namespace redlab::gui {

class SolverPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SolverPanel(const SceneDocument& document, QWidget* parent = nullptr);

  /// Shows the answer to a request: empty clears the message, else it is shown in red.
  void showResult(const QString& problem);
  QString message() const;

  // Fields, for tests.
  QComboBox* methodBox() const { return method_; }
  QDoubleSpinBox* lambdaField() const { return lambda_; }
  QLineEdit* mainWeightsField() const { return mainWeights_; }
  QLineEdit* dampingWeightsField() const { return dampingWeights_; }
  QCheckBox* taskBox(SceneTask task) const;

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
  void emitSettings();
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
  QDoubleSpinBox* lambda_{nullptr};
  QDoubleSpinBox* nullSpaceLambda_{nullptr};
  QLineEdit* mainWeights_{nullptr};
  QLineEdit* dampingWeights_{nullptr};
  /// The field of each method parameter, shown when the method's description reads it.
  std::vector<std::pair<ParameterField, QWidget*>> parameterFields_{};
  QCheckBox* orientation_{nullptr};
  QDoubleSpinBox* orientationWeight_{nullptr};
  QCheckBox* jointLimits_{nullptr};
  QDoubleSpinBox* w0_{nullptr};
  QDoubleSpinBox* p_{nullptr};
  QDoubleSpinBox* costGain_{nullptr};
  QCheckBox* obstacles_{nullptr};
  QDoubleSpinBox* obstacleWeight_{nullptr};
  QComboBox* criticalPoint_{nullptr};
  QDoubleSpinBox* recoveryGain_{nullptr};
  QDoubleSpinBox* gain_{nullptr};
  QDoubleSpinBox* maxSpeed_{nullptr};
  QLabel* message_{nullptr};
};

}  // namespace redlab::gui
