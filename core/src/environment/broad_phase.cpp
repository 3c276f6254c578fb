#include "redlab/environment/broad_phase.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <box2d/b2_dynamic_tree.h>

namespace redlab {

// One proxy per obstacle; the centre and radius each proxy was built for, to tell a move.
struct ObstacleBroadPhase::Tree {
  b2DynamicTree tree;
  std::vector<int> proxies;
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> radii;
  std::vector<int> found;
};

namespace {

// Added to every query's reach (m): the narrow phases compute their points from the frames
// with their own rounding (about 1e-16 of the arm's size), which the outward rounding below,
// relative to each coordinate, does not cover near the origin. Far below any distance that
// matters, so it adds no candidate in practice.
constexpr double kQuerySlack = 1e-9;

// Box2D's boxes are floats. Converting a double rounds to the nearest float, which may lie on
// either side; one further step outward covers that and the rounding of the double sums that
// made the bound (far below a float's step), so a bound only ever grows.
float lowerFloat(double value) {
  return std::nextafter(static_cast<float>(value), -std::numeric_limits<float>::infinity());
}

float upperFloat(double value) {
  return std::nextafter(static_cast<float>(value), std::numeric_limits<float>::infinity());
}

b2AABB outwardBox(const Eigen::Vector2d& low, const Eigen::Vector2d& high) {
  b2AABB box;
  box.lowerBound.Set(lowerFloat(low.x()), lowerFloat(low.y()));
  box.upperBound.Set(upperFloat(high.x()), upperFloat(high.y()));
  return box;
}

b2AABB discBox(const Eigen::Vector2d& centre, double radius) {
  return outwardBox(centre.array() - radius, centre.array() + radius);
}

void* asUserData(int index) {
  return reinterpret_cast<void*>(static_cast<std::intptr_t>(index));
}

int fromUserData(void* data) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(data));
}

struct Collect {
  const b2DynamicTree* tree;
  std::vector<int>* found;
  bool QueryCallback(int32 proxy) {
    found->push_back(fromUserData(tree->GetUserData(proxy)));
    return true;  // every overlapping proxy, not only the first
  }
};

}  // namespace

ObstacleBroadPhase::ObstacleBroadPhase() : tree_(std::make_unique<Tree>()) {}
ObstacleBroadPhase::~ObstacleBroadPhase() = default;
ObstacleBroadPhase::ObstacleBroadPhase(const ObstacleBroadPhase&)
    : tree_(std::make_unique<Tree>()) {}
ObstacleBroadPhase& ObstacleBroadPhase::operator=(const ObstacleBroadPhase& other) {
  if (this != &other)
    tree_ = std::make_unique<Tree>();
  return *this;
}
ObstacleBroadPhase::ObstacleBroadPhase(ObstacleBroadPhase&&) noexcept = default;
ObstacleBroadPhase& ObstacleBroadPhase::operator=(ObstacleBroadPhase&&) noexcept = default;

void ObstacleBroadPhase::update(const std::vector<Obstacle>& obstacles) {
  if (!tree_)  // moved from
    tree_ = std::make_unique<Tree>();
  Tree& t = *tree_;
  const int count = static_cast<int>(obstacles.size());
  if (static_cast<int>(t.proxies.size()) != count) {
    for (int proxy : t.proxies)
      t.tree.DestroyProxy(proxy);
    t.proxies.clear();
    t.centres.clear();
    t.radii.clear();
    t.found.clear();
    t.found.reserve(obstacles.size());
    t.proxies.reserve(obstacles.size());
    t.centres.reserve(obstacles.size());
    t.radii.reserve(obstacles.size());
    for (int o = 0; o < count; ++o) {
      const Obstacle& obstacle = obstacles[static_cast<std::size_t>(o)];
      t.proxies.push_back(
          t.tree.CreateProxy(discBox(obstacle.centre, obstacle.radius), asUserData(o)));
      t.centres.push_back(obstacle.centre);
      t.radii.push_back(obstacle.radius);
    }
    return;
  }
  for (int o = 0; o < count; ++o) {
    const Obstacle& obstacle = obstacles[static_cast<std::size_t>(o)];
    if (obstacle.centre == t.centres[o] && obstacle.radius == t.radii[o])
      continue;
    // The displacement lets Box2D stretch the fattened box ahead of a moving obstacle.
    const Eigen::Vector2d moved = obstacle.centre - t.centres[o];
    t.tree.MoveProxy(t.proxies[o], discBox(obstacle.centre, obstacle.radius),
                     b2Vec2(static_cast<float>(moved.x()), static_cast<float>(moved.y())));
    t.centres[o] = obstacle.centre;
    t.radii[o] = obstacle.radius;
  }
}

const std::vector<int>& ObstacleBroadPhase::nearSegment(const Eigen::Vector2d& a,
                                                        const Eigen::Vector2d& b, double reach) {
  if (!tree_)  // moved from: an empty index
    tree_ = std::make_unique<Tree>();
  Tree& t = *tree_;
  t.found.clear();
  if (!std::isfinite(reach)) {  // everything is within an infinite reach
    for (int o = 0; o < static_cast<int>(t.proxies.size()); ++o)
      t.found.push_back(o);
    return t.found;
  }
  const double grow = std::max(reach, 0.0) + kQuerySlack;
  Collect collect{&t.tree, &t.found};
  t.tree.Query(&collect, outwardBox(a.cwiseMin(b).array() - grow, a.cwiseMax(b).array() + grow));
  std::sort(t.found.begin(), t.found.end());
  return t.found;
}

int ObstacleBroadPhase::size() const {
  return tree_ ? static_cast<int>(tree_->proxies.size()) : 0;
}

}  // namespace redlab
