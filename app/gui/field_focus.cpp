#include "field_focus.h"

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QFocusFrame>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPainter>

#include "controls/number_field.h"

namespace redlab::gui {

namespace {

// QFocusFrame follows its widget through moves, resizes and scroll areas, and the style masks it
// to a frame around the widget; it is filled here with the highlight colour.
class FocusRing : public QFocusFrame {
 public:
  using QFocusFrame::QFocusFrame;

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Highlight));
  }
};

}  // namespace

FieldFocus::FieldFocus(QWidget& window, QWidget& home)
    : QObject(&window), window_(window), home_(home) {
  connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) { watch(now); });
  qApp->installEventFilter(this);
}

bool FieldFocus::inWindow(const QWidget* widget) const {
  // Up the parents rather than window(): a floating dock is a window of its own, and its
  // fields are still the main window's.
  for (const QWidget* w = widget; w != nullptr; w = w->parentWidget())
    if (w == &window_)
      return true;
  return false;
}

void FieldFocus::watch(QWidget* now) {
  if (!ring_) {
    ring_ = new FocusRing(&window_);
    ring_->setObjectName("focusRing");
  }
  ring_->setWidget(inWindow(now) && now != &home_ ? now : nullptr);
  // Above the neighbours rather than under the widget (Fusion's choice): a tab bar's ring
  // would hide under the page below it. The mask keeps the widget itself uncovered.
  if (ring_->widget() != nullptr)
    ring_->raise();
  auto* field = qobject_cast<QLineEdit*>(now);
  if (field == nullptr || !inWindow(field))
    return;
  // Queued: the field's own editingFinished (which applies the entry) runs first, so that
  // fieldEntered() sees whether the entry was refused.
  connect(field, &QLineEdit::returnPressed, this, &FieldFocus::fieldEntered,
          static_cast<Qt::ConnectionType>(Qt::QueuedConnection | Qt::UniqueConnection));
}

void FieldFocus::fieldEntered() {
  const auto* field = qobject_cast<const QLineEdit*>(sender());
  if (field == nullptr || !field->hasFocus())
    return;  // the user moved on already
  if (const auto* number = qobject_cast<const NumberField*>(field))
    if (number->showsRefusedEntry())
      return;
  home_.setFocus(Qt::OtherFocusReason);
}

bool FieldFocus::leaveField() {
  QWidget* focus = QApplication::focusWidget();
  auto* field = qobject_cast<QLineEdit*>(focus);
  if (field == nullptr || !inWindow(field))
    return false;
  // Dropped before the focus moves: leaving a field applies what it shows (editingFinished).
  if (auto* number = qobject_cast<NumberField*>(field)) {
    number->discardEntry();
  } else if (field->isModified()) {
    // setText() (the panel showing the value in effect) clears a line edit's undo history, so
    // undoing all of it brings back exactly the text the panel showed.
    while (field->isUndoAvailable())
      field->undo();
  }
  home_.setFocus(Qt::OtherFocusReason);
  return true;
}

bool FieldFocus::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    auto* widget = qobject_cast<QWidget*>(watched);
    const bool button = qobject_cast<QAbstractButton*>(watched) != nullptr ||
                        qobject_cast<QComboBox*>(watched) != nullptr;
    if (button && inWindow(widget) && key->key() == Qt::Key_Space &&
        key->modifiers() == Qt::NoModifier) {
      event->accept();
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace redlab::gui
