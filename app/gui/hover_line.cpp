#include "hover_line.h"

#include <QEvent>

#include <algorithm>

#include "canvas/arm_canvas.h"

namespace redlab::gui {

HoverLine::HoverLine(ArmCanvas& canvas) : QLabel(&canvas), canvas_(canvas) {
  setObjectName("hoverLine");
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setWordWrap(true);
  setStyleSheet(
      "QLabel { background: rgba(255, 255, 255, 215); border: 1px solid #b0b0b0;"
      " border-radius: 3px; padding: 2px 6px; color: #202020; }");
  hide();
  canvas_.installEventFilter(this);
  connect(&canvas_, &ArmCanvas::hoverTextChanged, this, [this](const QString& text) {
    setText(text);
    place();
  });
}

bool HoverLine::eventFilter(QObject* watched, QEvent* event) {
  if (watched == &canvas_ &&
      (event->type() == QEvent::Resize || event->type() == QEvent::FontChange))
    place();
  return QLabel::eventFilter(watched, event);
}

void HoverLine::place() {
  if (text().isEmpty()) {
    hide();
    return;
  }
  const int margin = 6;
  const int width = std::min(sizeHint().width(), canvas_.width() * 3 / 5);
  const int fitted = heightForWidth(width);
  const int height = fitted > 0 ? fitted : sizeHint().height();
  QRect place(canvas_.width() - width - margin, canvas_.height() - height - margin, width, height);
  if (canvas_.legendRect().toAlignedRect().intersects(place))
    place.moveTopLeft(QPoint(margin, margin));
  setGeometry(place);
  show();
  raise();
}

}  // namespace redlab::gui
