#pragma once
/// \file
/// The arm editor (Arm tab, Arm > Edit arm): a table of the joints, one row per joint with its
/// type (R or P), link length, limits (lower and upper, either may be left empty) and buffer;
/// buttons that add, remove and move joints; and the presets. Every change becomes one arm
/// edit (SceneDocument::setArm, one undo step); an arm the core refuses stays in the table,
/// the cell framed red and the reason below it, while the scene keeps the arm in effect.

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
  void setRow(int row, const Joint& joint);
  void updateButtons();

  SceneDocument& document_;
  QTableWidget* table_;
  QComboBox* presets_;
  QPushButton* add_;
  QPushButton* remove_;
  QPushButton* up_;
  QPushButton* down_;
  QLabel* message_;
  bool refreshing_{false};
  ArmModel shown_;        ///< The arm the table was last filled from.
  bool showsArm_{false};  ///< Whether the table shows shown_ (false after a refusal).
};

}  // namespace redlab::gui
