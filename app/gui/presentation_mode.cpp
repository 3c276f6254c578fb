#include "presentation_mode.h"

#include <QAction>
#include <QApplication>
#include <QEvent>
#include <QMainWindow>

#include "canvas/arm_canvas.h"

namespace redlab::gui {
namespace {

// Read from the back of a lecture hall: 15 pt where the desktop gives 9 to 12.
constexpr double kPresentationPointSize = 15.0;

}  // namespace

PresentationMode::PresentationMode(QMainWindow& window, ArmCanvas& canvas, QAction& action)
    : QObject(&window),
      window_(window),
      canvas_(canvas),
      action_(action),
      normalFont_(QApplication::font()) {
  connect(&action_, &QAction::toggled, this, &PresentationMode::follow);
}

QByteArray PresentationMode::normalGeometry() const {
  return action_.isChecked() ? normalGeometry_ : window_.saveGeometry();
}

void PresentationMode::follow(bool on) {
  canvas_.setPresentation(on);
  QFont font = normalFont_;
  if (on)
    font.setPointSizeF(kPresentationPointSize);
  QApplication::setFont(font);
  if (on) {
    normalGeometry_ = window_.saveGeometry();
    normalState_ = window_.windowState() & ~Qt::WindowFullScreen;
    // setWindowState() rather than showFullScreen(): the settings restore presentation before
    // main() shows the window, and the state must wait for that show instead of forcing one.
    window_.setWindowState(normalState_ | Qt::WindowFullScreen);
    return;
  }
  // The layouts take the normal font first: their minimum size, still the large text's until
  // the posted layout requests run, would otherwise make the window come back taller.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  // The window system gives back the normal geometry it kept while the window was full
  // screen (QWidget::normalGeometry()), and the state it had (maximised or not).
  window_.setWindowState(normalState_);
}

}  // namespace redlab::gui
