#pragma once
/// \file
/// What surrounds the arm at one instant: the obstacles (Sec. 2.4.2), with where they are and
/// how fast they move. This is per-step data, kept apart from the problem (arm, method, task
/// parameters) as Pinocchio keeps GeometryData apart from GeometryModel: the tasks read it at
/// every evaluation, so a moving obstacle or an edited one rebuilds nothing.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace redlab {

/// Thickness t of the links as the app draws them and Box2D checks them (m). Sec. 2.4.2 adds
/// the link thickness to the radius of the circle that encloses an obstacle to get r_o, so the
/// default body of an obstacle is r_o less this (defaultBodyRadius()).
inline constexpr double kDefaultLinkThickness = 0.02;

/// The radius of an obstacle's body when its file gives none: r_o - t with t =
/// kDefaultLinkThickness, the circle around the obstacle before Sec. 2.4.2 added the link
/// thickness; for r_o <= 2 t, where that would leave too little, r_o / 2. Always in (0, r_o)
/// for r_o > 0, and continuous in r_o.
double defaultBodyRadius(double influenceRadius);

/// A circular obstacle: its body, the Surface of Influence (SOI) around it, optionally moving.
struct Obstacle {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};    ///< x_o (m)
  double radius{0.1};                                 ///< r_o (m), link thickness included
  Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< x-dot_o (m/s), enters Eq. 2.106
  std::vector<int> links{};  ///< 0-based links it guards; empty means every link.
  /// r_b (m): the obstacle itself, what a link must not touch (Box2D checks links against a
  /// disc of this radius); 0 < r_b <= r_o. Unset: defaultBodyRadius(radius), so the body
  /// follows the SOI when r_o changes.
  std::optional<double> bodyRadius{};

  /// The body radius in effect: bodyRadius if set, else defaultBodyRadius(radius).
  double effectiveBodyRadius() const;
  bool guards(int link) const;
  bool operator==(const Obstacle& other) const;
  bool operator!=(const Obstacle& other) const { return !(*this == other); }
};

/// Throws std::invalid_argument naming the obstacle (1-based) unless every centre and velocity
/// is finite, every radius a finite number > 0 and every set body radius finite, > 0 and at
/// most the radius.
void checkObstacles(const std::vector<Obstacle>& obstacles);

class ObstacleBroadPhase;  // broad_phase.h

/// A view of the surroundings handed to AdditionalTask::evaluate(). It refers to obstacles the
/// caller owns (a scenario's, a session's) and copies nothing, so building one per step costs
/// no allocation; the obstacles must outlive the view. A default view has no obstacles.
class Environment {
 public:
  Environment() = default;
  /// Implicit, so that a scenario's obstacle list can be passed where an environment is asked.
  Environment(const std::vector<Obstacle>& obstacles) : obstacles_(&obstacles) {}  // NOLINT
  /// The obstacles with a broad phase that the tasks may update to them and ask which
  /// obstacles are near a link (broad_phase.h); null: the tasks consider every pair. The index
  /// is a cache, not part of the surroundings, so a const view may update it.
  Environment(const std::vector<Obstacle>& obstacles, ObstacleBroadPhase* broadPhase)
      : obstacles_(&obstacles), broadPhase_(broadPhase) {}

  const std::vector<Obstacle>& obstacles() const { return obstacles_ ? *obstacles_ : none(); }
  ObstacleBroadPhase* broadPhase() const { return broadPhase_; }

 private:
  static const std::vector<Obstacle>& none();
  const std::vector<Obstacle>* obstacles_{nullptr};
  ObstacleBroadPhase* broadPhase_{nullptr};
};

}  // namespace redlab
