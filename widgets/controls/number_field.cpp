#include "controls/number_field.h"

#include <QKeyEvent>
#include <QWheelEvent>

#include <cmath>
#include <string>
#include <utility>

#include "redlab/text/number_parsing.h"

namespace redlab::gui {
namespace {

// Enough digits that a value read from a file shows as it was written (0.00001, 12.5, 1e+07
// as 10000000), without the binary noise of a sum (0.30000000000000004).
constexpr int kSignificantDigits = 12;

QString shortNumber(double value) {
  return QString::number(value, 'g', kSignificantDigits);
}

}  // namespace

bool NumberRange::contains(double value) const {
  if (!std::isfinite(value))
    return false;
  if (wholeNumber && value != std::floor(value))
    return false;
  if (lowerOpen ? value <= lower : value < lower)
    return false;
  if (upperOpen ? value >= upper : value > upper)
    return false;
  return true;
}

QString NumberRange::describe() const {
  const QString kind = wholeNumber ? "a whole number" : "a number";
  const bool hasLower = std::isfinite(lower);
  const bool hasUpper = std::isfinite(upper);
  if (hasLower && hasUpper && !lowerOpen && !upperOpen)
    return QString("%1 from %2 to %3").arg(kind, shortNumber(lower), shortNumber(upper));
  QStringList bounds;
  if (hasLower)
    bounds << QString("%1 %2").arg(lowerOpen ? ">" : "≥", shortNumber(lower));
  if (hasUpper)
    bounds << QString("%1 %2").arg(upperOpen ? "<" : "≤", shortNumber(upper));
  return bounds.isEmpty() ? kind : kind + " " + bounds.join(" and ");
}

NumberRange atLeast(double lower, bool open) {
  NumberRange range;
  range.lower = lower;
  range.lowerOpen = open;
  return range;
}

NumberRange between(double lower, double upper) {
  NumberRange range;
  range.lower = lower;
  range.upper = upper;
  return range;
}

NumberRange wholeBetween(double lower, double upper) {
  NumberRange range = between(lower, upper);
  range.wholeNumber = true;
  return range;
}

NumberField::NumberField(QString name, NumberRange range, QString unit, QWidget* parent)
    : QLineEdit(parent), name_(std::move(name)), range_(range), unit_(std::move(unit)) {
  setToolTip(rangeMessage());
  // Enter or leaving the field, not every keystroke: "1" on the way to "100" is not an edit.
  connect(this, &QLineEdit::editingFinished, this, &NumberField::commit);
  setText(format(value_));
}

QString NumberField::rangeMessage() const {
  return QString("%1 must be %2%3")
      .arg(name_, range_.describe(), unit_.isEmpty() ? QString() : " " + unit_);
}

void NumberField::setValue(double value) {
  ++updates_;
  // While the value in effect stays the one an entry was refused against, the entry stays on
  // screen: a redraw of the panel must not make a refusal look like it was taken.
  if (refused_ && value == value_)
    return;
  value_ = value;
  setRefused(false);
  setText(format(value));
}

void NumberField::showRefused() {
  setRefused(true);
}

void NumberField::discardEntry() {
  setRefused(false);
  setText(format(value_));
}

QSize NumberField::sizeHint() const {
  QSize size = QLineEdit::sizeHint();
  if (digits_ > 0) {
    // QLineEdit sizes itself for 17 'x'; trade them for the digits this field needs.
    const QFontMetrics metrics = fontMetrics();
    const QString widest = QString(digits_, '0') + (unit_.isEmpty() ? QString() : " " + unit_);
    size.rwidth() += metrics.horizontalAdvance(widest) - 17 * metrics.horizontalAdvance('x');
  }
  return size;
}

QSize NumberField::minimumSizeHint() const {
  return digits_ > 0 ? sizeHint() : QLineEdit::minimumSizeHint();
}

QString NumberField::format(double value) const {
  const QString number = range_.wholeNumber && std::abs(value) < 1e15
                             ? QString::number(static_cast<long long>(std::llround(value)))
                             : shortNumber(value);
  return unit_.isEmpty() ? number : number + " " + unit_;
}

void NumberField::setRefused(bool refused) {
  if (refused == refused_)
    return;
  refused_ = refused;
  setStyleSheet(refused ? "QLineEdit { border: 2px solid #d55e00; color: #b03000; }" : QString());
}

void NumberField::commit() {
  QString entry = text().trimmed();
  if (!unit_.isEmpty() && entry.endsWith(unit_))
    entry = entry.chopped(unit_.size()).trimmed();
  if (text() == format(value_)) {
    setRefused(false);  // untouched, or the value in effect typed again
    return;
  }
  // The command line's grammar and messages (number_parsing.h): pi/2, 2*pi/3 and 1e-3 are
  // numbers here as they are in a flag; a count follows the rule of the file's whole numbers.
  const std::string typed = entry.toStdString();
  const NumberReading reading = range_.wholeNumber ? readWholeNumber(typed) : readNumber(typed);
  if (!reading.value) {
    setRefused(true);
    emit entryRejected(
        QString("%1: %2; %3").arg(name_, QString::fromStdString(reading.problem), rangeMessage()));
    return;
  }
  const double value = *reading.value;
  if (!range_.contains(value)) {
    setRefused(true);
    emit entryRejected(QString("%1 = %2 refused: %3").arg(name_, entry, rangeMessage()));
    return;
  }
  offer(value);
}

void NumberField::offer(double value) {
  setRefused(false);
  setText(format(value));
  if (value == value_)
    return;
  const int before = updates_;
  emit valueEdited(value);
  // Nobody answered with the value now in effect (a field on its own): the entry is.
  if (updates_ == before && !refused_)
    value_ = value;
}

void NumberField::stepBy(int steps) {
  double next = value_ + steps * step_;
  if (range_.wholeNumber)
    next = std::round(next);
  // Like a knob: the steps stop at the range's ends (an open end stays out of reach).
  if (next < range_.lower || (range_.lowerOpen && next <= range_.lower))
    next = range_.lowerOpen ? value_ : range_.lower;
  else if (next > range_.upper || (range_.upperOpen && next >= range_.upper))
    next = range_.upperOpen ? value_ : range_.upper;
  if (range_.contains(next))
    offer(next);
  selectAll();
}

bool NumberField::event(QEvent* event) {
  // Up and Down step this field; no window shortcut may take them from it. Page Up and Down
  // are left to the window: a presenter's remote sends them to walk a lesson's steps, and it
  // must do so wherever the focus is. Esc is the window's too: its one Esc action drops the
  // entry and gives the keys back to the canvas (keyPressEvent() only sees an Esc that no
  // action took, in a field outside the main window).
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    switch (key->key()) {
      case Qt::Key_Up:
      case Qt::Key_Down:
        event->accept();
        return true;
      default:
        break;
    }
  }
  return QLineEdit::event(event);
}

void NumberField::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Up:
      stepBy(1);
      return;
    case Qt::Key_Down:
      stepBy(-1);
      return;
    case Qt::Key_Escape:
      discardEntry();
      return;
    default:
      QLineEdit::keyPressEvent(event);
  }
}

void NumberField::wheelEvent(QWheelEvent* event) {
  // Only a field being edited takes the wheel; over any other the panel scrolls.
  if (!hasFocus()) {
    event->ignore();
    return;
  }
  const int steps = event->angleDelta().y() / 120;
  if (steps != 0)
    stepBy(steps);
  event->accept();
}

}  // namespace redlab::gui
