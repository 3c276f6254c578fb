#pragma once
/// \file
/// An independent physical collision check of the links against circular obstacles.
///
/// The avoidance task (tasks/obstacle_task.h) computes its distances analytically from the link
/// lines (Eq. 2.99-2.104). This check answers "did a link touch an obstacle?" with different
/// code, Box2D's world-free geometry queries (GJK distance and overlap), so the two can verify
/// each other. Box2D stays inside the .cpp; its float arithmetic limits the agreement to about
/// 1e-6 m.
///
/// Geometry and radii. Each link is a capsule (the segment swept by a disc of diameter
/// `linkThickness`) or a thin box of that thickness; each obstacle is a disc. Which disc is one
/// choice, ObstacleDisc:
///  - Body (the default): the obstacle itself, of radius Obstacle::effectiveBodyRadius(), the
///    scenario's `body_radius` or by default r_o - 0.02 m. Overlap is a *contact with the body*,
///    what a physical link must never do. This is the one definition the app, the CLI and
///    compareVariants() use. The book's r_o already contains the link thickness and a safety
///    allowance (Sec. 2.4.2: circles "with diameters larger than the largest obstacle
///    dimension", to whose radii "the thickness of the manipulator links should also be
///    added"), so the avoidance task, which switches on only inside the SOI and then holds the
///    distance, leaves a guarded link of Example 2.9 about 9 mm off the default body
///    (tests/core/environment/collision_check_test.cpp);
///  - SurfaceOfInfluence: the disc of radius r_o = Obstacle::radius. With thickness 0
///    (linkLineVersusSoi()) overlap means "the link line entered the SOI" (d_c <= r_o with the
///    clamped critical point of Eq. 2.102), the event the avoidance task reacts to and no
///    collision: Example 2.9's link settles about 1 mm inside it.
///
/// The check covers every link against every obstacle; Obstacle::links (which links the
/// avoidance task guards) is ignored on purpose, since an unguarded link can hit an obstacle
/// just as well.

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/broad_phase.h"
#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"

// Box2D's warm-start record of a distance query; its header stays inside the .cpp.
struct b2SimplexCache;

namespace redlab {

/// How a link's body is modelled around the segment from x_i to x_{i+1}.
enum class LinkShape {
  /// The segment with rounded ends of radius thickness / 2 (a stadium). The default.
  Capsule,
  /// A rectangle of the link's length by `thickness`, square ends flush with the joints.
  ThinBox,
};

/// Which disc stands for an obstacle.
enum class ObstacleDisc {
  /// The obstacle's body, radius Obstacle::effectiveBodyRadius(). The default.
  Body,
  /// Its surface of influence, radius r_o (Obstacle::radius).
  SurfaceOfInfluence,
};

/// What bodies the check builds. A link of zero current length (a prismatic link retracted to
/// length 0) is a disc of radius thickness / 2 whatever the shape. The defaults are the app's
/// and the CLI's: 2 cm capsules against the obstacles' bodies.
struct CollisionCheckOptions {
  double linkThickness{kDefaultLinkThickness};  ///< Full link thickness t (m), >= 0.
  LinkShape shape{LinkShape::Capsule};
  ObstacleDisc obstacleDisc{ObstacleDisc::Body};

  /// Line links against the SOI itself: overlap means the link line entered the SOI.
  static CollisionCheckOptions linkLineVersusSoi() {
    return {0.0, LinkShape::Capsule, ObstacleDisc::SurfaceOfInfluence};
  }
};

/// The Box2D answer for one (link, obstacle) pair.
struct LinkObstacleContact {
  int link{0};      ///< 0-based link index
  int obstacle{0};  ///< index into the obstacle list
  /// Distance between the link body and the obstacle body (m); 0 when they touch or overlap
  /// (Box2D reports no penetration depth).
  double clearance{0.0};
  bool overlapping{false};  ///< The bodies touch or overlap.
  /// Closest points on the two bodies' surfaces. When overlapping, Box2D puts both at the
  /// midpoint between the closest points of the link's core (segment or box) and the centre.
  Eigen::Vector2d pointOnLink{Eigen::Vector2d::Zero()};
  Eigen::Vector2d pointOnObstacle{Eigen::Vector2d::Zero()};
  double obstacleBodyRadius{0.0};       ///< Radius of the disc checked (m): r_b or r_o
  double obstacleInfluenceRadius{0.0};  ///< r_o, the SOI radius it came from (m)
};

/// The answer for one posture.
struct CollisionReport {
  std::vector<LinkObstacleContact> pairs{};  ///< Every checked pair, obstacle-major order.
  bool anyOverlap{false};
  /// Smallest clearance over all pairs (+infinity without pairs); the first pair attaining it
  /// gives closestLink / closestObstacle (-1 without pairs).
  double minClearance{std::numeric_limits<double>::infinity()};
  int closestLink{-1};
  int closestObstacle{-1};
};

/// The answer for a recorded run. Step indices are 0-based instants of the run (column k - 1
/// of a kept history). It grows with the number of contact episodes, never with the steps:
/// a run of 10^7 steps streamed through a RunCollisionMonitor keeps a few numbers.
struct RunCollisionSummary {
  /// One pair entering contact: the first step of an overlap episode.
  struct Touch {
    int step{0};
    int link{0};
    int obstacle{0};
    double time{0.0};  ///< The instant's time (s)
  };
  /// Touches kept in `touches`; touchCount counts them all.
  static constexpr std::size_t kTouchesKept = 1000;

  int collidingSteps{0};       ///< Instants with at least one overlapping pair.
  int firstCollidingStep{-1};  ///< -1 without any
  int lastCollidingStep{-1};
  std::vector<Touch> touches{};  ///< The first kTouchesKept, in step order; a pair that
                                 ///< separates and re-enters contact appears once per episode.
  int touchCount{0};             ///< Every episode, including those not kept.
  double minClearance{std::numeric_limits<double>::infinity()};
  int minClearanceStep{-1};  ///< First instant attaining minClearance (-1: no instants/pairs).
  double minClearanceTime{0.0};

  bool collided() const { return collidingSteps > 0; }
};

/// Throws std::invalid_argument unless the link thickness is a finite number >= 0.
void checkCollisionOptions(const CollisionCheckOptions& options);

/// Reusable checker for a live loop: it keeps its frame-point buffer and fills a caller-owned
/// report in place, so repeated checks of the same arm and obstacle count do not allocate.
class CollisionChecker {
 public:
  /// Validates the options (see checkCollisionOptions()).
  explicit CollisionChecker(CollisionCheckOptions options = {});

  /// Checks every link of `model` at posture q against every obstacle at its current centre,
  /// writing the answer into `report`. Throws std::invalid_argument for a bad posture, a
  /// non-finite obstacle or a body radius that is not in (0, r_o].
  void check(const ArmModel& model, const Eigen::VectorXd& q,
             const std::vector<Obstacle>& obstacles, CollisionReport& report);

  /// The options the checker builds its bodies with.
  const CollisionCheckOptions& options() const { return options_; }

 private:
  CollisionCheckOptions options_;
  Eigen::Matrix2Xd points_;
};

/// One-shot form of CollisionChecker::check(): all links against all obstacles at posture q.
CollisionReport checkCollisions(const ArmModel& model, const Eigen::VectorXd& q,
                                const std::vector<Obstacle>& obstacles,
                                const CollisionCheckOptions& options = {});

/// Checks the instants of a run one by one as they come (a streamed run's
/// TrajectoryRecording::onStep through RunReporter, motion/run_report.h, or a kept history's
/// columns through checkTrajectory() there). A moving obstacle is placed at
/// centre + velocity * t for the instant's time t (the run starts at t = 0), the same
/// constant-velocity motion the avoidance task's x-dot_o assumes. Pairs whose bounding boxes lie
/// further apart than the smallest clearance found so far are not handed to Box2D: they can
/// neither touch nor lower the minimum, so the summary equals that of measuring every pair.
/// After the first instant the broad phase (broad_phase.h) names the pairs near enough to be
/// measured, so an instant costs what is near the arm, not links x obstacles.
class RunCollisionMonitor {
 public:
  /// Validates the options (see checkCollisionOptions()). Keeps references to `model` and
  /// `obstacles`, which must outlive the monitor.
  RunCollisionMonitor(const ArmModel& model, const std::vector<Obstacle>& obstacles,
                      CollisionCheckOptions options = {});
  ~RunCollisionMonitor();
  RunCollisionMonitor(const RunCollisionMonitor&) = delete;
  RunCollisionMonitor& operator=(const RunCollisionMonitor&) = delete;
  /// Checks instant `step` (0-based, in increasing order) at time t and posture q. Throws
  /// std::invalid_argument for a bad posture.
  void add(int step, double time, const Eigen::Ref<const Eigen::VectorXd>& q);
  const RunCollisionSummary& summary() const { return summary_; }

 private:
  const ArmModel& model_;
  const std::vector<Obstacle>& obstacles_;
  CollisionCheckOptions options_;
  std::vector<Obstacle> placed_;  ///< The obstacles where they are at the instant's time.
  CollisionReport report_;
  Eigen::Matrix2Xd points_;
  Eigen::VectorXd q_;
  std::vector<b2SimplexCache> caches_;  ///< Box2D's warm starts, one per pair
  std::vector<bool> wasOverlapping_;    ///< Per pair, at the previous instant
  std::vector<int> overlapping_;        ///< The pairs set in wasOverlapping_, ascending
  std::vector<int> nowOverlapping_;     ///< The same for the instant being checked
  std::vector<int> measured_;           ///< Pairs the broad phase names at this instant
  ObstacleBroadPhase broadPhase_;       ///< Of placed_
  RunCollisionSummary summary_;

  void addNear(int step, double time);
};

}  // namespace redlab
