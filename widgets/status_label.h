#pragma once
/// \file
/// A label of a fixed number of text lines for the status bar. A word-wrapping QLabel asks for
/// as many lines as its text needs, so a long message grew the status bar and made the canvas
/// above it jump; this one keeps its height, clips what does not fit and shows the whole text
/// as its tooltip.

#include <QLabel>
#include <QSize>
#include <QString>

namespace redlab::gui {

class StatusLabel : public QLabel {
  Q_OBJECT

 public:
  explicit StatusLabel(int lines = 2, QWidget* parent = nullptr);

  /// Sets the text (plain or rich) and the same text as the tooltip.
  void showText(const QString& text);

  bool hasHeightForWidth() const override { return false; }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 private:
  int height() const;
  int lines_;
};

}  // namespace redlab::gui
