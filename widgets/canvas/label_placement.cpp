#include "canvas/label_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "redlab/math_constants.h"

namespace redlab::gui {
namespace {

// The search: rings kRingStep pixels apart out to kSearchReach beyond the gap, each tried in
// kDirections directions.
constexpr double kRingStep = 8.0;
constexpr double kSearchReach = 480.0;
constexpr int kDirections = 24;
// A label turned away from its preferred side costs as much as this many pixels farther out
// per radian.
constexpr double kTurnCost = 40.0;
// A direction within this of an axis (as a sine) centres the label across it.
constexpr double kAlignSpread = 0.38;

double pointSegmentDistance(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double lengthSquared = QPointF::dotProduct(ab, ab);
  double t = 0.0;
  if (lengthSquared > 0.0)
    t = std::clamp(QPointF::dotProduct(p - a, ab) / lengthSquared, 0.0, 1.0);
  const QPointF d = p - (a + t * ab);
  return std::hypot(d.x(), d.y());
}

// Liang-Barsky: whether the segment a-b passes through the closed rectangle.
bool segmentMeetsRect(const QPointF& a, const QPointF& b, const QRectF& rect) {
  const double dx = b.x() - a.x();
  const double dy = b.y() - a.y();
  double t0 = 0.0;
  double t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x() - rect.left(), rect.right() - a.x(), a.y() - rect.top(),
                       rect.bottom() - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0)
        return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1)
      return false;
  }
  return true;
}

}  // namespace

double pointRectDistance(const QPointF& point, const QRectF& rect) {
  const double dx = std::max({rect.left() - point.x(), 0.0, point.x() - rect.right()});
  const double dy = std::max({rect.top() - point.y(), 0.0, point.y() - rect.bottom()});
  return std::hypot(dx, dy);
}

double segmentRectDistance(const QPointF& a, const QPointF& b, const QRectF& rect) {
  if (segmentMeetsRect(a, b, rect))
    return 0.0;
  double distance = std::min(pointRectDistance(a, rect), pointRectDistance(b, rect));
  for (const QPointF& corner :
       {rect.topLeft(), rect.topRight(), rect.bottomLeft(), rect.bottomRight()})
    distance = std::min(distance, pointSegmentDistance(corner, a, b));
  return distance;
}

void LabelPlacer::avoidSegment(const QPointF& a, const QPointF& b, double halfWidth) {
  const QRectF reach =
      QRectF(a, b).normalized().adjusted(-halfWidth, -halfWidth, halfWidth, halfWidth);
  segments_.push_back({a, b, halfWidth, reach});
}

void LabelPlacer::avoidDisc(const QPointF& centre, double radius) {
  const QRectF reach(centre.x() - radius, centre.y() - radius, 2.0 * radius, 2.0 * radius);
  discs_.push_back({centre, radius, reach});
}

void LabelPlacer::avoidRect(const QRectF& rect) {
  rects_.push_back(rect);
}

bool LabelPlacer::isClear(const QRectF& rect) const {
  // A rectangle outside an obstacle's reach box is at least the half width (radius) away from
  // it: only the others need the exact distance.
  for (const Segment& segment : segments_)
    if (segment.reach.intersects(rect) &&
        segmentRectDistance(segment.a, segment.b, rect) < segment.halfWidth)
      return false;
  for (const Disc& disc : discs_)
    if (disc.reach.intersects(rect) && pointRectDistance(disc.centre, rect) < disc.radius)
      return false;
  for (const QRectF& other : rects_)
    if (other.intersects(rect))
      return false;
  return true;
}

QRectF LabelPlacer::place(const QPointF& anchor, const QSizeF& size, double preferredAngle,
                          double gap) {
  // The rectangle that touches the point `distance` from the anchor in direction `angle` and
  // lies beyond it: its left edge there when the direction points right, its bottom edge when
  // it points up, its corner on a diagonal, centred on the point when it points straight along
  // an axis (the classic label positions around a point, made continuous).
  const auto candidate = [&](double distance, double angle) {
    const QPointF u(std::cos(angle), std::sin(angle));
    const QPointF contact = anchor + distance * u;
    const double sx = std::clamp(u.x() / kAlignSpread, -1.0, 1.0);
    const double sy = std::clamp(u.y() / kAlignSpread, -1.0, 1.0);
    const QPointF topLeft(contact.x() - 0.5 * (1.0 - sx) * size.width(),
                          contact.y() - 0.5 * (1.0 - sy) * size.height());
    return QRectF(topLeft, size);
  };
  // Of the clear candidates inside the bounds, the one nearest to the anchor, a turn away from
  // the preferred direction counting as kTurnCost pixels per radian; the rings stop once their
  // distance alone costs more than the best found.
  std::optional<QRectF> best;
  double bestCost = std::numeric_limits<double>::infinity();
  std::optional<QRectF> outside;  // clear, but past the bounds
  for (double distance = gap; distance <= gap + kSearchReach && distance < bestCost;
       distance += kRingStep) {
    for (int k = 0; k < kDirections; ++k) {
      const int turn = (k + 1) / 2;
      const double deviation = turn * 2.0 * kPi / kDirections;
      const double cost = distance + kTurnCost * deviation;
      if (cost >= bestCost)
        continue;
      const QRectF rect =
          candidate(distance, preferredAngle + (k % 2 == 1 ? deviation : -deviation));
      if (!isClear(rect))
        continue;
      if (!bounds_.contains(rect)) {
        if (!outside)
          outside = rect;
        continue;
      }
      best = rect;
      bestCost = cost;
    }
  }
  const QRectF chosen = best ? *best : outside.value_or(candidate(gap, preferredAngle));
  rects_.push_back(chosen);
  return chosen;
}

double freeSideAngle(const std::vector<QPointF>& directions) {
  std::vector<double> angles;
  for (const QPointF& d : directions)
    if (std::hypot(d.x(), d.y()) > 1e-9)
      angles.push_back(std::atan2(d.y(), d.x()));
  if (angles.empty())
    return -0.5 * kPi;  // up on the screen
  if (angles.size() == 1)
    return angles.front() + kPi;
  std::sort(angles.begin(), angles.end());
  double widest = -1.0;
  double bisector = angles.front() + kPi;
  for (std::size_t k = 0; k < angles.size(); ++k) {
    const double from = angles[k];
    const double to = k + 1 < angles.size() ? angles[k + 1] : angles.front() + 2.0 * kPi;
    if (to - from > widest) {
      widest = to - from;
      bisector = 0.5 * (from + to);
    }
  }
  return bisector;
}

}  // namespace redlab::gui
