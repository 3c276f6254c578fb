#pragma once
/// \file
/// Presentation mode (View > Presentation, F5): large lines and text, and the window full
/// screen, as a projector wants it. The checkable action is the one truth: everything here
/// follows its toggled() signal, so F5, Shift+F5, Esc, the menu and the saved settings cannot
/// disagree about whether the window is presenting.

#include <QByteArray>
#include <QFont>
#include <QObject>

class QAction;
class QMainWindow;

namespace redlab::gui {

class ArmCanvas;

class PresentationMode : public QObject {
  Q_OBJECT

 public:
  /// Follows `action` (checkable) for `window` and its `canvas`; all three must outlive this.
  PresentationMode(QMainWindow& window, ArmCanvas& canvas, QAction& action);

  /// The window's geometry as QWidget::saveGeometry() writes it outside presentation: while
  /// presenting, the one taken just before the window went full screen. Saving this rather
  /// than the full-screen geometry brings the window back at its own size and place.
  QByteArray normalGeometry() const;

 private:
  void follow(bool on);

  QMainWindow& window_;
  ArmCanvas& canvas_;
  QAction& action_;
  /// The font the desktop gave the app, which need not be 10 pt (the tests' offscreen platform
  /// gives 12 pt): leaving presentation brings it back rather than a fixed size.
  QFont normalFont_;
  QByteArray normalGeometry_;
  /// Maximised or not before presenting, so that leaving restores that state too.
  Qt::WindowStates normalState_{Qt::WindowNoState};
};

}  // namespace redlab::gui
