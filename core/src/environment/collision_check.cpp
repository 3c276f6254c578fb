#include "redlab/environment/collision_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_distance.h>
#include <box2d/b2_polygon_shape.h>

#include "redlab/kinematics/kinematics.h"

namespace redlab {
namespace {

// Below this current length (m) a link has no usable direction and Box2D's box would be
// degenerate, so the link is a disc. Far below float resolution at arm scale (~1e-7 m).
constexpr double kZeroLength = 1e-9;

b2Vec2 toBox2d(const Eigen::Vector2d& v) {
  return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y()));
}

Eigen::Vector2d fromBox2d(const b2Vec2& v) {
  return Eigen::Vector2d(v.x, v.y);
}

double obstacleDiscRadius(const Obstacle& obstacle, int index,
                          const CollisionCheckOptions& options) {
  if (!obstacle.centre.allFinite() || !obstacle.velocity.allFinite() ||
      !std::isfinite(obstacle.radius) || obstacle.radius < 0.0)
    throw std::invalid_argument("obstacle " + std::to_string(index + 1) +
                                ": centre, velocity and radius must be finite, radius >= 0");
  if (options.obstacleDisc == ObstacleDisc::SurfaceOfInfluence)
    return obstacle.radius;
  const double radius = obstacle.effectiveBodyRadius();
  if (!(std::isfinite(radius) && radius > 0.0 && radius <= obstacle.radius))
    throw std::invalid_argument("obstacle " + std::to_string(index + 1) +
                                ": the body radius must be > 0 and at most the radius of the "
                                "surface of influence");
  return radius;
}

// Measures one link body, from `start` to `end`, against a disc of `bodyRadius` at `centre`.
//
// A capsule, which Box2D 2.4 lacks as a shape, is given as a proxy of its core segment (world
// coordinates, identity transform) with radius t/2; a link of zero length is a single point
// with that radius, i.e. a disc. A box is a real b2PolygonShape in local coordinates, centred
// on the link's midpoint and turned to its direction by its b2Transform. The disc sits at its
// centre.
//
// Box2D 2.4.1 semantics relied on: b2Distance runs GJK on the cores (segment, box, point) and,
// with useRadii, subtracts the two proxy radii when the core distance exceeds their sum;
// otherwise (touching or overlapping) it returns distance 0 and both points at the midpoint of
// the core closest points. So for the capsule "distance <= 0" is the overlap test.
// b2TestOverlap is the same query with a tiny tolerance; it is used for the box because that
// is a real shape.
//
// `cache` carries GJK's final simplex from the previous posture of the same pair: consecutive
// samples of a run differ little, so starting from it saves iterations (b2Distance flushes a
// cache that no longer fits). A fresh cache has count 0.
LinkObstacleContact measurePair(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                const Eigen::Vector2d& centre, double bodyRadius,
                                const CollisionCheckOptions& options, b2SimplexCache& cache) {
  const Eigen::Vector2d axis = end - start;
  const bool hasLength = axis.squaredNorm() > kZeroLength * kZeroLength;
  const float halfThickness = static_cast<float>(0.5 * options.linkThickness);
  // A box of thickness 0 would be a degenerate polygon; it is the bare segment anyway.
  const bool asBox = options.shape == LinkShape::ThinBox && hasLength && halfThickness > 0.0f;

  b2CircleShape disc;  // centred on its local origin
  disc.m_radius = static_cast<float>(bodyRadius);
  b2DistanceInput input;
  input.transformA.SetIdentity();
  input.transformB.p = toBox2d(centre);
  input.transformB.q.SetIdentity();
  input.useRadii = true;
  input.proxyB.Set(&disc, 0);

  // The proxies point into these, so they live as long as the query.
  const b2Vec2 core[2] = {toBox2d(start), toBox2d(end)};
  b2PolygonShape box;
  if (asBox) {
    const double length = std::sqrt(axis.squaredNorm());
    // The rotation straight from the link direction; atan2 and then Box2D's sinf/cosf cost
    // more than the distance query itself.
    input.transformA.p = toBox2d(0.5 * (start + end));
    input.transformA.q.c = static_cast<float>(axis.x() / length);
    input.transformA.q.s = static_cast<float>(axis.y() / length);
    box.SetAsBox(static_cast<float>(0.5 * length), halfThickness);
    // SetAsBox gives every polygon a skin of b2_polygonRadius (1 cm), which is there for
    // contact stability in a simulation; here it would make the link 2 cm thicker than asked.
    box.m_radius = 0.0f;
    input.proxyA.Set(&box, 0);
  } else {
    if (!hasLength)
      cache.count = 0;  // the proxy has one vertex; the cache may name a second
    input.proxyA.Set(core, hasLength ? 2 : 1, halfThickness);
  }

  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);

  LinkObstacleContact contact;
  contact.overlapping = asBox ? b2TestOverlap(&box, 0, &disc, 0, input.transformA, input.transformB)
                              : output.distance <= 0.0f;
  contact.clearance = contact.overlapping ? 0.0 : static_cast<double>(output.distance);
  contact.pointOnLink = fromBox2d(output.pointA);
  contact.pointOnObstacle = fromBox2d(output.pointB);
  contact.obstacleBodyRadius = bodyRadius;
  return contact;
}

}  // namespace

void checkCollisionOptions(const CollisionCheckOptions& options) {
  if (!std::isfinite(options.linkThickness) || options.linkThickness < 0.0)
    throw std::invalid_argument("link thickness must be a finite number >= 0");
}

CollisionChecker::CollisionChecker(CollisionCheckOptions options) : options_(options) {
  checkCollisionOptions(options_);
}

namespace {

// Above this (m) Box2D's float answer cannot differ from the exact distance: a pair whose
// bounding boxes are further apart than the smallest clearance so far plus this cannot become
// the new minimum, even after rounding.
constexpr double kFloatAllowance = 1e-5;

// A lower bound on the distance between a link body (within thickness / 2 of its segment,
// whether capsule or box) and a disc: the gap between their axis-aligned bounding boxes.
double boundingBoxGap(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                      double halfThickness, const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d low = start.cwiseMin(end).array() - halfThickness;
  const Eigen::Vector2d high = start.cwiseMax(end).array() + halfThickness;
  const double gapX = std::max(low.x() - (centre.x() + radius), (centre.x() - radius) - high.x());
  const double gapY = std::max(low.y() - (centre.y() + radius), (centre.y() - radius) - high.y());
  return std::max({gapX, gapY, 0.0});
}

// Every link (segments between the columns of `points`) against every obstacle at its current
// centre. `caches`, when given, holds one GJK warm start per pair in report order.
//
// A pair whose bounding boxes are more than `skipBeyond` + kFloatAllowance apart is not
// measured: it cannot touch, and cannot be closer than skipBeyond. Its report entry then holds
// that box gap as its clearance (a lower bound) and no closest points. A run's check passes the
// smallest clearance met so far, which is all it keeps; a single posture passes infinity, so
// every pair is measured.
void checkPairs(const Eigen::Matrix2Xd& points, const std::vector<Obstacle>& obstacles,
                const CollisionCheckOptions& options, CollisionReport& report,
                b2SimplexCache* caches,
                double skipBeyond = std::numeric_limits<double>::infinity()) {
  const int links = static_cast<int>(points.cols()) - 1;
  report.pairs.resize(obstacles.size() * static_cast<std::size_t>(links));
  report.anyOverlap = false;
  report.minClearance = std::numeric_limits<double>::infinity();
  report.closestLink = -1;
  report.closestObstacle = -1;

  std::size_t next = 0;
  for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
    const Obstacle& obstacle = obstacles[o];
    const double bodyRadius = obstacleDiscRadius(obstacle, o, options);
    for (int link = 0; link < links; ++link) {
      b2SimplexCache fresh;
      fresh.count = 0;
      b2SimplexCache& cache = caches ? caches[next] : fresh;
      LinkObstacleContact& contact = report.pairs[next++];
      const double gap =
          std::isfinite(skipBeyond)
              ? boundingBoxGap(points.col(link), points.col(link + 1), 0.5 * options.linkThickness,
                               obstacle.centre, bodyRadius)
              : 0.0;
      if (gap > skipBeyond + kFloatAllowance) {
        contact = LinkObstacleContact{};
        contact.clearance = gap;
        contact.obstacleBodyRadius = bodyRadius;
      } else {
        contact = measurePair(points.col(link), points.col(link + 1), obstacle.centre, bodyRadius,
                              options, cache);
      }
      contact.link = link;
      contact.obstacle = o;
      contact.obstacleInfluenceRadius = obstacle.radius;
      report.anyOverlap = report.anyOverlap || contact.overlapping;
      if (contact.clearance < report.minClearance) {
        report.minClearance = contact.clearance;
        report.closestLink = link;
        report.closestObstacle = o;
      }
    }
  }
}

}  // namespace

void CollisionChecker::check(const ArmModel& model, const Eigen::VectorXd& q,
                             const std::vector<Obstacle>& obstacles, CollisionReport& report) {
  framePoints(model, q, points_);  // validates q
  checkPairs(points_, obstacles, options_, report, nullptr);
}

CollisionReport checkCollisions(const ArmModel& model, const Eigen::VectorXd& q,
                                const std::vector<Obstacle>& obstacles,
                                const CollisionCheckOptions& options) {
  CollisionChecker checker(options);
  CollisionReport report;
  checker.check(model, q, obstacles, report);
  return report;
}

RunCollisionMonitor::RunCollisionMonitor(const ArmModel& model,
                                         const std::vector<Obstacle>& obstacles,
                                         CollisionCheckOptions options)
    : model_(model), obstacles_(obstacles), options_(options), placed_(obstacles) {
  checkCollisionOptions(options_);
  const std::size_t pairs = obstacles.size() * static_cast<std::size_t>(model.dof());
  caches_.resize(pairs);
  for (b2SimplexCache& cache : caches_)
    cache.count = 0;
  wasOverlapping_.assign(pairs, false);
  // Reserved once: an instant then fills them without allocating.
  overlapping_.reserve(pairs);
  nowOverlapping_.reserve(pairs);
  measured_.reserve(pairs);
}

RunCollisionMonitor::~RunCollisionMonitor() = default;

void RunCollisionMonitor::add(int step, double time, const Eigen::Ref<const Eigen::VectorXd>& q) {
  for (std::size_t o = 0; o < obstacles_.size(); ++o)
    placed_[o].centre = obstacles_[o].centre + obstacles_[o].velocity * time;
  q_ = q;
  framePoints(model_, q_, points_);  // validates q
  if (std::isfinite(summary_.minClearance)) {
    addNear(step, time);
    return;
  }
  // The first instant with pairs measures every one of them: nothing bounds the minimum yet.
  checkPairs(points_, placed_, options_, report_, caches_.data(), summary_.minClearance);
  // Built here, where the obstacles have just been checked, so that the later instants only
  // compare them with the index.
  broadPhase_.update(placed_);

  RunCollisionSummary& s = summary_;
  if (report_.anyOverlap) {
    ++s.collidingSteps;
    if (s.firstCollidingStep < 0)
      s.firstCollidingStep = step;
    s.lastCollidingStep = step;
  }
  for (std::size_t p = 0; p < report_.pairs.size(); ++p) {
    const LinkObstacleContact& contact = report_.pairs[p];
    if (contact.overlapping && !wasOverlapping_[p]) {
      ++s.touchCount;
      if (s.touches.size() < RunCollisionSummary::kTouchesKept)
        s.touches.push_back({step, contact.link, contact.obstacle, time});
    }
    wasOverlapping_[p] = contact.overlapping;
  }
  overlapping_.clear();
  for (std::size_t p = 0; p < report_.pairs.size(); ++p)
    if (wasOverlapping_[p])
      overlapping_.push_back(static_cast<int>(p));
  if (report_.minClearance < s.minClearance) {
    s.minClearance = report_.minClearance;
    s.minClearanceStep = step;
    s.minClearanceTime = time;
  }
}

// An instant once the minimum is finite: the pairs that checkPairs() would measure (their
// bounding boxes within the minimum so far) are those the broad phase names within that reach
// and whose box gap passes the same test, measured in the same (obstacle-major) order with the
// same warm starts; every other pair can neither touch nor lower the minimum. So the summary is
// the one measuring every pair gives.
void RunCollisionMonitor::addNear(int step, double time) {
  RunCollisionSummary& s = summary_;
  const int links = static_cast<int>(points_.cols()) - 1;
  const double halfThickness = 0.5 * options_.linkThickness;
  const double skipBeyond = s.minClearance;
  broadPhase_.update(placed_);
  measured_.clear();
  for (int link = 0; link < links; ++link)
    for (int o : broadPhase_.nearSegment(points_.col(link), points_.col(link + 1),
                                         halfThickness + skipBeyond + kFloatAllowance))
      measured_.push_back(o * links + link);
  std::sort(measured_.begin(), measured_.end());

  bool anyOverlap = false;
  double minClearance = std::numeric_limits<double>::infinity();
  nowOverlapping_.clear();
  for (int p : measured_) {
    const int o = p / links;
    const int link = p % links;
    const Obstacle& obstacle = placed_[static_cast<std::size_t>(o)];
    const double bodyRadius = obstacleDiscRadius(obstacle, o, options_);
    if (boundingBoxGap(points_.col(link), points_.col(link + 1), halfThickness, obstacle.centre,
                       bodyRadius) > skipBeyond + kFloatAllowance)
      continue;
    const LinkObstacleContact contact =
        measurePair(points_.col(link), points_.col(link + 1), obstacle.centre, bodyRadius, options_,
                    caches_[static_cast<std::size_t>(p)]);
    minClearance = std::min(minClearance, contact.clearance);
    if (!contact.overlapping)
      continue;
    anyOverlap = true;
    nowOverlapping_.push_back(p);
    if (!wasOverlapping_[static_cast<std::size_t>(p)]) {
      ++s.touchCount;
      if (s.touches.size() < RunCollisionSummary::kTouchesKept)
        s.touches.push_back({step, link, o, time});
    }
  }
  for (int p : overlapping_)
    wasOverlapping_[static_cast<std::size_t>(p)] = false;
  for (int p : nowOverlapping_)
    wasOverlapping_[static_cast<std::size_t>(p)] = true;
  overlapping_.swap(nowOverlapping_);

  if (anyOverlap) {
    ++s.collidingSteps;
    if (s.firstCollidingStep < 0)
      s.firstCollidingStep = step;
    s.lastCollidingStep = step;
  }
  if (minClearance < s.minClearance) {
    s.minClearance = minClearance;
    s.minClearanceStep = step;
    s.minClearanceTime = time;
  }
}

}  // namespace redlab
