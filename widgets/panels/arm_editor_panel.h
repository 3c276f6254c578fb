#pragma once
/// \file
/// The arm editor (Arm tab, Arm > Edit arm): a table of the joints, one row per joint with its
/// type (R or P), link length, limits (lower and upper, either may be left empty) and buffer;
/// buttons that add, remove and move joints; and the presets, whose box names the scene's arm
/// (or "custom"). Every change becomes one arm edit (SceneDocument::setArm, one undo step); an
/// arm the core refuses stays in the table, the cell framed red and the reason below it, while
/// the scene keeps the arm in effect. A joint turned between R and P gets the new type's
/// default limits, and a note under the table says so and where q_i was clamped to.

#include <QWidget>

#include "redlab/kinematics/arm_model.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace redlab::gui {

class SceneDocument;

class ArmEditorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ArmEditorPanel(SceneDocument& document, QWidget* parent = nullptr);

  /// Columns of the table.
  enum Column { TypeColumn, LengthColumn, LowerColumn, UpperColumn, BufferColumn, ColumnCount };

  QTableWidget* table() const { return table_; }
  /// The message under the table (empty when the last change was taken).
  QString message() const;
  /// The note under the table on what a taken change also did (empty when none).
  QString note() const;
  /// The preset box (its current item is the scene's arm, or the last, "custom").
  QComboBox* presetBox() const { return presets_; }
  /// The arm the table shows, as typed; false (and `problem` naming the joint and column)
  /// when a cell is not a number.
  bool tableArm(ArmModel& arm, QString& problem) const;
  /// Shows the outcome of an arm request: empty when it was taken.
  void showResult(const QString& problem);

 signals:
  void armRequested(const redlab::ArmModel& arm);

 private:
  void refresh();
  /// tableArm(), showing the problem when there is one.
  bool readTable(ArmModel& arm);
  void requestTableArm();
  void addJoint();
  void removeJoint();
  void moveJoint(int offset);
  void usePreset();
  /// The type box of `row` changed: that joint is retyped with its new type's limits.
  void changeType(int row);
  void setRow(int row, const Joint& joint);
  void updateButtons();
  /// Points the preset box at the preset `arm` is, or at "custom".
  void showPresetOf(const ArmModel& arm);
  void showNote(const QString& note);

  SceneDocument& document_;
  QTableWidget* table_;
  QComboBox* presets_;
  QPushButton* usePreset_;
  QPushButton* add_;
  QPushButton* remove_;
  QPushButton* up_;
  QPushButton* down_;
  QLabel* message_;
  QLabel* note_;
  bool refreshing_{false};
  ArmModel shown_;        ///< The arm the table was last filled from.
  bool showsArm_{false};  ///< Whether the table shows shown_ (false after a refusal).
};

}  // namespace redlab::gui
