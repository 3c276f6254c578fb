#pragma once
// The distance of a point from a segment, which the run's path deviation (the straight line)
// and the thinning of a drawn stroke both measure.

#include <algorithm>

#include <Eigen/Core>

namespace redlab::detail {

inline double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  const double t =
      lengthSquared > 0.0 ? std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace redlab::detail
