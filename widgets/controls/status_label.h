#pragma once
/// \file
/// A label of a fixed number of text lines for the status bar. A word-wrapping QLabel asks for
/// as many lines as its text needs, so a long message grew the status bar and made the canvas
/// above it jump; this one keeps its height, ends what does not fit with an ellipsis, and shows
/// the whole text as its tooltip.

#include <QLabel>
#include <QSize>
#include <QString>

namespace redlab::gui {

class StatusLabel : public QLabel {
  Q_OBJECT

 public:
  explicit StatusLabel(int lines = 2, QWidget* parent = nullptr);

  /// Sets the text, rich text (escape plain text with toHtmlEscaped()), and the same text as
  /// the tooltip.
  void showText(const QString& text);

  bool hasHeightForWidth() const override { return false; }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;
  /// The text as given to showText(), before any eliding.
  const QString& fullText() const { return full_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  int height() const;
  /// Shows full_ when it fits in `lines_` lines of the current width, else its plain text
  /// cut after `lines_` lines with an ellipsis.
  void fitText();
  int lines_;
  QString full_;
};

}  // namespace redlab::gui
