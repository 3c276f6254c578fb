#pragma once
/// \file
/// A field for one number that never clamps or drops what was typed. It reads what the command
/// line reads (redlab/text/number_parsing.h): 0.25, -1e-3, pi/2 or 2*pi/3, and a count such as
/// 1e3 in a whole-number field. The range it checks is
/// the one the core's edit and the scenario format allow; an entry inside it is emitted as
/// valueEdited(), an entry outside it (or not a number) stays in the field, framed red, and
/// entryRejected() says which field it is and what it allows, while the value in effect stays.
/// Up and Down and the wheel over a focused field step the value and stop at the range's ends,
/// as a knob stops; Escape brings back the value in effect. Page Up and Down are the window's
/// (a lesson's next and previous step), not the field's, and so is Esc in the main window,
/// whose Esc action drops the entry the same way and gives the keys back to the canvas.

#include <QLineEdit>
#include <QString>

#include <limits>

namespace redlab::gui {

/// The values a field accepts: an interval, each end open or closed, optionally whole numbers.
struct NumberRange {
  double lower{-std::numeric_limits<double>::infinity()};
  double upper{std::numeric_limits<double>::infinity()};
  bool lowerOpen{false};  ///< The lower end itself is not allowed (> lower).
  bool upperOpen{false};  ///< The upper end itself is not allowed (< upper).
  bool wholeNumber{false};

  /// Whether `value` is finite, lies in the range and is whole when asked.
  bool contains(double value) const;
  /// "a number > 0", "a whole number from 1 to 100000", "a number from 2 to 100".
  QString describe() const;
};

/// Any number >= lower (or > lower with `open`).
NumberRange atLeast(double lower, bool open = false);
/// Any number from lower to upper, both included.
NumberRange between(double lower, double upper);
/// A whole number from lower to upper, both included.
NumberRange wholeBetween(double lower, double upper);

class NumberField : public QLineEdit {
  Q_OBJECT

 public:
  /// `name` is the field's name in messages ("λ", "N"); `unit`, if any, is shown after the
  /// number and may be typed or left out.
  NumberField(QString name, NumberRange range, QString unit = {}, QWidget* parent = nullptr);

  /// The value in effect: the one last shown with setValue() or accepted from the user.
  double value() const { return value_; }
  /// Shows the value in effect (the document's). A refused entry stays on screen, red, while
  /// the value it was refused against is still the one in effect.
  void setValue(double value);
  const NumberRange& range() const { return range_; }
  const QString& name() const { return name_; }
  /// How far Up, Down and the wheel move the value.
  void setSingleStep(double step) { step_ = step; }
  /// Whether the field shows an entry that was refused.
  bool showsRefusedEntry() const { return refused_; }
  /// The document refused the entry just emitted (a rule the range does not express): frame
  /// it red and keep it on screen; the value in effect stays.
  void showRefused();
  /// Drops a refused entry: the field shows the value in effect again.
  void discardEntry();
  /// "N must be a whole number from 1 to 100000".
  QString rangeMessage() const;
  /// Makes the field as wide as `count` digits (0: QLineEdit's width), in the current font.
  void setWidthInDigits(int count) {
    digits_ = count;
    updateGeometry();
  }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  /// The user entered a valid value different from the one in effect.
  void valueEdited(double value);
  /// The user's entry was refused; `message` names the field, the entry and the range.
  void entryRejected(const QString& message);

 protected:
  bool event(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void commit();
  void offer(double value);
  void stepBy(int steps);
  QString format(double value) const;
  void setRefused(bool refused);

  QString name_;
  NumberRange range_;
  QString unit_;
  double value_{0.0};
  double step_{1.0};
  bool refused_{false};
  int digits_{0};
  int updates_{0};  ///< Counts setValue() calls, to see whether an emitted edit was answered.
};

}  // namespace redlab::gui
