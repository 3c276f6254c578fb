#include "redlab/motion/path_simplification.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "kinematics/segment_distance.h"

namespace redlab {
namespace {

std::vector<Eigen::Vector2d> distinctPoints(const std::vector<Eigen::Vector2d>& stroke) {
  constexpr double kSamePoint = 1e-9;
  std::vector<Eigen::Vector2d> points;
  for (const Eigen::Vector2d& point : stroke)
    if (points.empty() || (point - points.back()).norm() > kSamePoint)
      points.push_back(point);
  return points;
}

}  // namespace

std::vector<Eigen::Vector2d> simplifyStroke(const std::vector<Eigen::Vector2d>& stroke,
                                            int maxPoints, double tolerance) {
  if (maxPoints < 2)
    throw std::invalid_argument("simplifyStroke: maxPoints must be at least 2");
  const std::vector<Eigen::Vector2d> points = distinctPoints(stroke);
  const int count = static_cast<int>(points.size());
  if (count <= 2)
    return points;
  // Indices into `points` of the vertices kept, in order.
  std::vector<int> kept{0, count - 1};
  while (static_cast<int>(kept.size()) < maxPoints) {
    double farthest = -1.0;
    int farthestPoint = -1;
    std::size_t segment = 0;
    for (std::size_t s = 0; s + 1 < kept.size(); ++s)
      for (int i = kept[s] + 1; i < kept[s + 1]; ++i) {
        const double d = detail::distanceToSegment(points[i], points[kept[s]], points[kept[s + 1]]);
        if (d > farthest) {
          farthest = d;
          farthestPoint = i;
          segment = s;
        }
      }
    if (farthestPoint < 0 || farthest <= tolerance)
      break;
    kept.insert(kept.begin() + static_cast<std::ptrdiff_t>(segment) + 1, farthestPoint);
  }
  std::vector<Eigen::Vector2d> simplified;
  simplified.reserve(kept.size());
  std::transform(kept.begin(), kept.end(), std::back_inserter(simplified),
                 [&](int i) { return points[i]; });
  return simplified;
}

}  // namespace redlab
