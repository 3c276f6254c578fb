#include "controls/status_label.h"

#include <QEvent>
#include <QFontMetrics>
#include <QTextDocument>
#include <QTextLayout>

namespace redlab::gui {

StatusLabel::StatusLabel(int lines, QWidget* parent) : QLabel(parent), lines_(lines) {
  setWordWrap(true);
  setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
}

void StatusLabel::showText(const QString& text) {
  full_ = text;
  // <qt> makes the tooltip rich text too: an escaped "&gt;" with no tag would show as typed.
  setToolTip("<qt>" + text + "</qt>");
  fitText();
}

void StatusLabel::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  fitText();
}

void StatusLabel::changeEvent(QEvent* event) {
  QLabel::changeEvent(event);
  if (event->type() == QEvent::FontChange)
    fitText();
}

void StatusLabel::fitText() {
  const int width = contentsRect().width() - 2 * margin() - indent();
  QTextDocument document;
  document.setDefaultFont(font());
  document.setDocumentMargin(0);
  // Always rich text: Qt's guess calls text without a tag plain, and then an escaped "&gt;"
  // (the status of an sns run, "s >= 0.95") showed as "&gt;".
  document.setHtml(full_);
  const QFontMetrics metrics = fontMetrics();
  document.setTextWidth(width);
  if (width <= 0 || document.size().height() <= lines_ * metrics.lineSpacing() + 2) {
    setTextFormat(Qt::RichText);
    setText(full_);
    return;
  }
  // Too long: lay the plain text out in lines of this width, keep `lines_` of them and end
  // the last with an ellipsis. Rich text loses its bold here, never its words' order.
  const QString plain = document.toPlainText().simplified();
  // A character's width to spare: QLabel wraps again where a line it is given is a hair
  // wider than it measures, and a third line would show cut in half (seen in F5).
  const int lineWidth = width - metrics.averageCharWidth();
  QTextLayout layout(plain, font());
  layout.beginLayout();
  QStringList shown;
  for (int row = 0; row < lines_; ++row) {
    QTextLine line = layout.createLine();
    if (!line.isValid())
      break;
    line.setLineWidth(lineWidth);
    if (row + 1 == lines_)
      shown << metrics.elidedText(plain.mid(line.textStart()), Qt::ElideRight, lineWidth);
    else
      shown << plain.mid(line.textStart(), line.textLength()).trimmed();
  }
  layout.endLayout();
  setTextFormat(Qt::PlainText);
  setText(shown.join('\n'));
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
