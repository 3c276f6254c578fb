#pragma once
/// \file
/// Compare mode's table: one row per arm (the scene's method, then each variant) with the
/// figures a lecture compares them by, and buttons to add the current method as a variant or
/// remove one. The ghost arms themselves are drawn by the canvas.

#include <QTimer>
#include <QWidget>

class QPushButton;
class QTableWidget;

namespace redlab::gui {

class SceneDocument;

class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ComparePanel(const SceneDocument& document, QWidget* parent = nullptr);

  /// The table's columns in order. The status comes beside the arm's name: on a narrow window
  /// the table scrolls sideways, and the column a comparison is read by must not be the one
  /// scrolled off.
  enum Column {
    kArmColumn,
    kStatusColumn,
    kErrorColumn,
    kDeviationColumn,
    kRateColumn,
    kClearanceColumn,
    kLimitColumn,
    kContactColumn,
    kSolveColumn,
    kDriftColumn,
    kColumnCount
  };

  QTableWidget* table() const { return table_; }
  QPushButton* addButton() const { return add_; }
  /// Fills the table from the document now (the timer does it a few times a second).
  void refresh();

 signals:
  void addVariantRequested(const QString& label);
  void removeVariantRequested(int index);

 private:
  const SceneDocument& document_;
  QTableWidget* table_{nullptr};
  QPushButton* add_{nullptr};
  QPushButton* remove_{nullptr};
  QTimer timer_;
};

}  // namespace redlab::gui
