#pragma once
/// \file
/// What is under the pointer, shown on the canvas itself in a corner: a line of its own under
/// the plots cost the canvas 30 lines on a projector, and the eye is on the canvas while
/// hovering anyway. The line takes the first corner that covers neither the legend nor the
/// object it describes (an obstacle in the bottom-right corner sends it to the bottom-left).

#include <QLabel>
#include <QPointF>
#include <QRectF>

namespace redlab::gui {

class ArmCanvas;
class SceneDocument;

class HoverLine : public QLabel {
  Q_OBJECT

 public:
  /// A child of `canvas` named "hoverLine" that shows the canvas's hoverTextChanged() texts;
  /// `document` is the canvas's, whose obstacles give the size of what is described.
  HoverLine(ArmCanvas& canvas, const SceneDocument& document);

  /// The box (canvas pixels) of what the line describes: the hovered handle's object, or the
  /// pointer's neighbourhood.
  QRectF describedBox() const;

 protected:
  /// Keeps the line in its corner when the canvas changes size or font, and follows the
  /// pointer, which is on what the line describes.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Sizes the line to its text (at most 3/5 of the canvas wide) and puts it in the first of
  /// the bottom-right, bottom-left, top-left and top-right corners that keeps it off the legend
  /// and describedBox(); hidden while empty.
  void place();

  ArmCanvas& canvas_;
  const SceneDocument& document_;
  QPointF pointer_{-1000.0, -1000.0};  ///< The pointer on the canvas, as last moved.
};

}  // namespace redlab::gui
