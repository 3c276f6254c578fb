#pragma once
/// \file
/// What is under the pointer, shown on the canvas itself at its bottom-right corner (the scale
/// bar has the left one): a line of its own under the plots cost the canvas 30 lines on a
/// projector, and the eye is on the canvas while hovering anyway.

#include <QLabel>

namespace redlab::gui {

class ArmCanvas;

class HoverLine : public QLabel {
  Q_OBJECT

 public:
  /// A child of `canvas` named "hoverLine" that shows the canvas's hoverTextChanged() texts.
  explicit HoverLine(ArmCanvas& canvas);

 protected:
  /// Keeps the line in its corner when the canvas changes size or font.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Sizes the line to its text (at most 3/5 of the canvas wide) and puts it in the canvas's
  /// bottom-right corner, or the top-left one when the legend sits there; hidden while empty.
  void place();

  ArmCanvas& canvas_;
};

}  // namespace redlab::gui
