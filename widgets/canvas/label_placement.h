#pragma once
/// \file
/// Places text labels on the canvas clear of what they must not cover: the links (thick
/// segments), the joints (discs), the legend and the labels placed before. Plain geometry in
/// pixels, with no painting, so that the painter and the tests share it.

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <vector>

namespace redlab::gui {

/// The distance in pixels between the segment a–b and a rectangle (0 when they meet).
double segmentRectDistance(const QPointF& a, const QPointF& b, const QRectF& rect);
/// The distance in pixels between a point and a rectangle (0 inside it).
double pointRectDistance(const QPointF& point, const QRectF& rect);

class LabelPlacer {
 public:
  /// Labels stay inside `bounds` (the viewport) whenever a clear place exists there.
  explicit LabelPlacer(const QRectF& bounds) : bounds_(bounds) {}

  /// A segment drawn `halfWidth` pixels either side of a–b (a link) that no label may touch.
  void avoidSegment(const QPointF& a, const QPointF& b, double halfWidth);
  /// A disc (a joint, the sweep of a rate arc) that no label may touch.
  void avoidDisc(const QPointF& centre, double radius);
  /// A rectangle (the legend, a label placed before) that no label may touch.
  void avoidRect(const QRectF& rect);
  /// Whether `rect` touches nothing to avoid.
  bool isClear(const QRectF& rect) const;

  /// The rectangle of `size` that touches nothing to avoid, about `gap` pixels or more from
  /// `anchor`, nearest to it and to the direction `preferredAngle` (radians in pixel
  /// coordinates, y down): rings of growing distance are searched in 24 directions, and a turn
  /// away from the preferred direction counts as a longer distance. A label right of the
  /// anchor starts there, one above it ends there, one on a diagonal has its corner there. The
  /// rectangle is then avoided by the labels placed after it. If no clear place lies within the
  /// bounds, a clear one past them is returned, and failing that the nearest in the preferred
  /// direction.
  QRectF place(const QPointF& anchor, const QSizeF& size, double preferredAngle, double gap);

 private:
  // Each obstacle carries the box within which a candidate can come too near it: the
  // placement tries some thousand candidates per label, and most are far from most links.
  struct Segment {
    QPointF a;
    QPointF b;
    double halfWidth{0.0};
    QRectF reach;
  };
  struct Disc {
    QPointF centre;
    double radius{0.0};
    QRectF reach;
  };

  QRectF bounds_;
  std::vector<Segment> segments_;
  std::vector<Disc> discs_;
  std::vector<QRectF> rects_;
};

/// The direction (radians, pixel coordinates) that bisects the widest angle between the
/// `directions` leaving a point: the free side of a joint between its links. With no
/// direction it is straight up.
double freeSideAngle(const std::vector<QPointF>& directions);

}  // namespace redlab::gui
