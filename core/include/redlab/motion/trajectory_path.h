#pragma once
/// \file
/// End-effector paths other than the book's straight line: a polyline through
/// chosen points and a circle run K times, both traversed over the period T. For such a path
/// step 3 plans v_k = x-dot_d(t_k) + K_p (x_d(t_k) - x_k) instead of Eq. 2.69, so the
/// position error stays bounded instead of being divided out as t approaches T.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace redlab {

enum class PathType {
  Line,      ///< The straight line of Eq. 2.69 with alpha (the default).
  Polyline,  ///< From x_1 through `points` in order, at constant speed along the arc length.
  Circle,    ///< Around `centre` through x_1, `cycles` times.
};

enum class CircleDirection { CounterClockwise, Clockwise };

/// The path of a plan as the scenario file gives it. The start x_1 = f(q_1) is not part of
/// it: the polyline starts there and the circle's radius and start angle follow from it.
struct TrajectoryPath {
  PathType type{PathType::Line};
  std::vector<Eigen::Vector2d> points{};            ///< Polyline: the points after x_1 (m).
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};  ///< Circle: c (m).
  int cycles{1};                                    ///< Circle: K >= 1.
  CircleDirection direction{CircleDirection::CounterClockwise};
};

/// The scenario format's word for a path type ("line", "polyline", "circle").
const char* pathTypeKey(PathType type);
/// The scenario format's word for a direction ("ccw", "cw").
const char* circleDirectionKey(CircleDirection direction);

/// The smallest circle radius |x_1 - c| and polyline length a run accepts (m): below it the
/// path's speed is a quotient of rounding errors.
inline constexpr double kMinPathSize = 1e-9;
/// The largest path gain K_p (1/s) a plan accepts: K_p dt must stay of order one at the
/// shortest intervals a file allows, or the tracking loop oscillates.
inline constexpr double kMaxPathGain = 1e6;

/// What is wrong with a path started at x_1: the field of the scenario format at fault
/// (`path.points`, `path.centre`, `path.cycles`, `trajectory.intervals`) and the problem.
struct PathIssue {
  std::string field{};
  std::string problem{};
};

/// The smallest N >= `intervals` that `cycles` (K >= 1) divides: N rounded up so that each of
/// the K cycles ends on a step (the app rounds an N so, a file and the CLI refuse it).
long long roundUpToCycles(long long intervals, int cycles);
/// Why N = `intervals` cannot run K = `cycles` circles, naming the nearest multiples of K
/// ("N = 1000 must be a multiple of K = 3: 999 or 1002"); empty when K divides N.
std::string cyclesMultipleProblem(long long intervals, int cycles);

/// A note for the status line that N was rounded up from `from` to `to` for K cycles.
std::string cyclesRoundingNote(long long from, long long to, int cycles);

/// A circle through x_1 made to fit an arm's reach: its centre and radius |x_1 - c|.
struct CircleFit {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
  double radius{0.0};
  double wantedRadius{0.0};  ///< |x_1 - c| of the circle asked for.
  bool shrunk{false};        ///< The circle asked for left the reach.
};

/// The largest circle through `start` (x_1) whose centre lies on the ray from x_1 toward
/// `centre`, of radius at most |x_1 - centre|, that keeps every point within the annulus
/// inner <= |x| <= outer (reachAnnulus(), arm_reach.h): a point of the circle outside it is one
/// that no posture reaches, so the run would end stretched short of its path. Its farthest point
/// from the base is |c| + rho and its nearest | |c| - rho |, which both grow or shrink with rho
/// monotonically as c moves along the ray, so the bound is found in closed form. A radius below
/// kMinPathSize means no circle fits there (x_1 on the annulus's edge, facing out).
CircleFit fitCircleToReach(const Eigen::Vector2d& start, const Eigen::Vector2d& centre,
                           double inner, double outer);

/// Checks a path (other than a line) against its start x_1 and the plan's N: points and
/// centre finite, a polyline with at least one point and a length of at least kMinPathSize,
/// a circle of radius at least kMinPathSize, K >= 1 and N a multiple of K. nullopt when fine.
std::optional<PathIssue> findPathIssue(const TrajectoryPath& path, const Eigen::Vector2d& start,
                                       int intervals);

/// The path's shape as points to draw, from its start x_1: a polyline's vertices (x_1 first), a
/// circle at every degree of one loop (all K loops are the same), nothing for a line (its end
/// is the target). A circle of zero radius is the one point x_1.
std::vector<Eigen::Vector2d> pathOutline(const TrajectoryPath& path, const Eigen::Vector2d& start);

/// x_d(t) and x-dot_d(t) of a path started at x_1 with period T; a line has none (use
/// Eq. 2.69). Construct only for a path findPathIssue() accepts.
class PathReference {
 public:
  /// Precomputes the polyline's cumulative arc length or the circle's radius and start angle.
  PathReference(const TrajectoryPath& path, const Eigen::Vector2d& start, double period);

  /// x_d(t) and x-dot_d(t) for 0 <= t <= T (t is clamped to that range). Polyline: the point
  /// at arc length s = L t / T; its velocity is that of the segment on which t lies, at a
  /// vertex the segment that starts there, at t = T the last segment's. Circle:
  /// c + rho [cos theta, sin theta] with theta(t) = theta_0 +- 2 pi K t / T.
  void evaluate(double t, Eigen::Vector2d& position, Eigen::Vector2d& velocity) const;
  Eigen::Vector2d position(double t) const;
  Eigen::Vector2d velocity(double t) const;
  /// x_d(T): the polyline's last point, the circle's start x_1.
  Eigen::Vector2d end() const;
  /// Total length L of the polyline, 2 pi rho K of the circle (m).
  double length() const;

 private:
  PathType type_;
  double period_;
  // Polyline: vertices x_1, p_1, ..., p_M and the arc length at each vertex.
  std::vector<Eigen::Vector2d> vertices_{};
  std::vector<double> arcLength_{};
  // Circle.
  Eigen::Vector2d centre_{Eigen::Vector2d::Zero()};
  double radius_{0.0};
  double startAngle_{0.0};
  double angularRate_{0.0};  ///< d theta / dt = +-2 pi K / T
};

}  // namespace redlab
