#include "status_label.h"

#include <QFontMetrics>

namespace redlab::gui {

StatusLabel::StatusLabel(int lines, QWidget* parent) : QLabel(parent), lines_(lines) {
  setWordWrap(true);
  setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
}

void StatusLabel::showText(const QString& text) {
  setText(text);
  setToolTip(text);
}

int StatusLabel::height() const {
  // The font follows presentation mode (F5), so the height is worked out when asked.
  const QMargins margins = contentsMargins();
  return lines_ * fontMetrics().lineSpacing() + margins.top() + margins.bottom() + 2;
}

QSize StatusLabel::sizeHint() const {
  return {QLabel::sizeHint().width(), height()};
}

QSize StatusLabel::minimumSizeHint() const {
  return {QLabel::minimumSizeHint().width(), height()};
}

}  // namespace redlab::gui
