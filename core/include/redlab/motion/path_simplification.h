#pragma once
/// \file
/// A stroke drawn with the mouse as a polyline path (Path > Draw): the mouse gives
/// a point per move event, hundreds along a stroke, most of them on nearly straight stretches.
/// The path keeps the few that carry its shape, at most a fixed number, so that its vertices
/// stay few enough to drag one by one and the scenario file stays readable.

#include <vector>

#include <Eigen/Core>

namespace redlab {

/// The most vertices a drawn path keeps.
inline constexpr int kMaxDrawnPathPoints = 64;

/// Thins `stroke` to at most `maxPoints` (>= 2) of its own points: the first and the last
/// always, then, one at a time, the point farthest from the thinned polyline's segment over it
/// (Douglas-Peucker's rule, taken greedily so that the count is bounded), until that distance is
/// at most `tolerance` (m) or `maxPoints` are kept. Consecutive points closer than 1e-9 m are
/// merged first. A stroke of fewer than two distinct points comes back as its distinct points.
std::vector<Eigen::Vector2d> simplifyStroke(const std::vector<Eigen::Vector2d>& stroke,
                                            int maxPoints, double tolerance);

}  // namespace redlab
