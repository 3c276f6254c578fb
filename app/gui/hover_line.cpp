#include "hover_line.h"

#include <QEvent>
#include <QMouseEvent>

#include <algorithm>
#include <array>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"

namespace redlab::gui {
namespace {

// Half the side of the box around a point-like object or the pointer (px): the target's ring
// with its cross is 18 px in radius, a handle's square some 10.
constexpr double kPointReach = 20.0;

QRectF around(const QPointF& centre, double half) {
  return {centre.x() - half, centre.y() - half, 2.0 * half, 2.0 * half};
}

}  // namespace

HoverLine::HoverLine(ArmCanvas& canvas, const SceneDocument& document)
    : QLabel(&canvas), canvas_(canvas), document_(document) {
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
  if (watched == &canvas_) {
    // Seen before the canvas handles the move, so the text it emits finds the pointer here.
    if (event->type() == QEvent::MouseMove)
      pointer_ = static_cast<QMouseEvent*>(event)->localPos();
    if (event->type() == QEvent::Resize || event->type() == QEvent::FontChange)
      place();
  }
  return QLabel::eventFilter(watched, event);
}

QRectF HoverLine::describedBox() const {
  QRectF box = around(pointer_, kPointReach);
  const CanvasHandle handle = canvas_.handleAt(pointer_);
  const int count = static_cast<int>(document_.obstacles().size());
  const int joints = document_.model().dof();
  switch (handle.kind) {
    case CanvasHandle::Kind::ObstacleBody:
    case CanvasHandle::Kind::ObstacleRadius:
      if (handle.index >= 0 && handle.index < count) {
        // The whole surface of influence: the line describes its radius and clearance.
        const double radius = canvas_.view().toPixels(document_.obstacles()[handle.index].radius);
        box |= around(canvas_.obstaclePixel(handle.index), radius + 4.0);
      }
      break;
    case CanvasHandle::Kind::Target:
      box |= around(canvas_.targetPixel(), kPointReach);
      break;
    case CanvasHandle::Kind::Link:
      if (handle.index >= 0 && handle.index < joints)
        box |= QRectF(canvas_.jointPixel(handle.index), canvas_.jointPixel(handle.index + 1))
                   .normalized()
                   .adjusted(-10, -10, 10, 10);
      break;
    default:
      break;
  }
  return box;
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
  const int right = canvas_.width() - width - margin;
  const int bottom = canvas_.height() - height - margin;
  const std::array<QRect, 4> corners = {
      QRect(right, bottom, width, height), QRect(margin, bottom, width, height),
      QRect(margin, margin, width, height), QRect(right, margin, width, height)};
  const QRect legend = canvas_.legendRect().toAlignedRect();
  const QRect described = describedBox().toAlignedRect();
  // The first corner clear of both; failing that, the first clear of the object described,
  // which matters more than the legend (drawn under the line, and movable).
  const QRect* chosen = nullptr;
  for (const QRect& corner : corners)
    if (!chosen && !corner.intersects(legend) && !corner.intersects(described))
      chosen = &corner;
  for (const QRect& corner : corners)
    if (!chosen && !corner.intersects(described))
      chosen = &corner;
  setGeometry(chosen ? *chosen : corners.front());
  show();
  raise();
}

}  // namespace redlab::gui
