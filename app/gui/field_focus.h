#pragma once
/// \file
/// Where the keyboard goes after a text field: the canvas, whose keys (Space, Home, Left, Right,
/// End) drive the run. Enter in a field applies the entry and gives the focus back; Esc drops an
/// entry not yet applied and gives it back too (leaveField(), called by the window's Esc). While
/// a button or a box has the focus, Space is its own (press, toggle, open), as everywhere on the
/// desktop, and not the window's play/pause. Whatever has the focus, apart from the canvas
/// (which draws its own), wears a ring in the highlight colour: the style's own focus mark is
/// a one-pixel outline that a projector loses.

#include <QFocusFrame>
#include <QObject>
#include <QPointer>

class QEvent;
class QWidget;

namespace redlab::gui {

class FieldFocus : public QObject {
  Q_OBJECT

 public:
  /// Watches the fields of `window` and hands the focus back to `home`; both must outlive this.
  FieldFocus(QWidget& window, QWidget& home);

  /// If a text field of the window has the focus: drops its entry not yet applied (a number
  /// field shows its value in effect again, another field its text before the typing) and
  /// gives the focus to the home widget. False, doing nothing, when no field has the focus.
  bool leaveField();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// A field of the window got the focus: its Enter will hand the focus back.
  void watch(QWidget* now);
  /// After Enter: the focus goes home, unless the field refused the entry (it stays framed red
  /// with the cursor in it, to be corrected).
  void fieldEntered();
  bool inWindow(const QWidget* widget) const;

  QWidget& window_;
  QWidget& home_;
  /// Lives beside its widget (a child of the widget's parent), so a panel that rebuilds its
  /// fields may take it along: made again when gone.
  QPointer<QFocusFrame> ring_;
};

}  // namespace redlab::gui
