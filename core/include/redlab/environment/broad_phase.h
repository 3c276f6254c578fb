#pragma once
/// \file
/// The broad phase: which obstacles may be near a link, found without measuring every
/// (link, obstacle) pair. The avoidance task (its distance queries, Eq. 2.99-2.104) and the
/// run's Box2D check (collision_check.h) both ask it, so that a step costs what is near the arm
/// rather than what is in the room. Behind it is Box2D's dynamic AABB tree (b2DynamicTree), whose
/// type stays in the .cpp.
///
/// The tree holds one box per obstacle around its surface of influence (radius r_o, which
/// contains the body r_b <= r_o); a query is the box of a link segment grown by a reach. The
/// answer is conservative: every obstacle whose SOI disc lies within `reach` of the segment is
/// listed, and some that do not may be (the boxes are wider than the discs, and Box2D fattens
/// them so that a slowly moving obstacle rarely re-enters the tree). Box2D's boxes are floats;
/// every bound is rounded outward, so the rounding only adds candidates.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"

namespace redlab {

/// A reusable index of the obstacles. It is a cache: update() brings it to the obstacles as
/// they are now, and a copy is an empty index that fills on its first update().
class ObstacleBroadPhase {
 public:
  ObstacleBroadPhase();
  ~ObstacleBroadPhase();
  /// Copies nothing of the index (it is rebuilt by the copy's first update()).
  ObstacleBroadPhase(const ObstacleBroadPhase&);
  ObstacleBroadPhase& operator=(const ObstacleBroadPhase&);
  ObstacleBroadPhase(ObstacleBroadPhase&&) noexcept;
  ObstacleBroadPhase& operator=(ObstacleBroadPhase&&) noexcept;

  /// Brings the index to `obstacles` (their centres and r_o). An obstacle that did not move
  /// costs one comparison, one that moved re-enters the tree only when it leaves its fattened
  /// box; a new obstacle count rebuilds the tree, which allocates, once. The obstacles must be
  /// finite (checkObstacles()).
  void update(const std::vector<Obstacle>& obstacles);

  /// The indices, ascending, of the obstacles whose surface of influence may come within
  /// `reach` (m, >= 0) of the segment from `a` to `b`, as of the last update(). The list is the
  /// index's own and holds until the next query; filling it allocates nothing once update()
  /// has run for this obstacle count.
  const std::vector<int>& nearSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      double reach);

  /// Number of obstacles in the index.
  int size() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace redlab
