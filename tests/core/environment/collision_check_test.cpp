// The Box2D collision check: hand-made postures with known answers, agreement with the
// analytic critical-point distance of the avoidance task, the obstacle's body against its
// surface of influence, and recorded runs of Example 2.9 with and without avoidance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include "redlab/environment/collision_check.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "sample_arms.h"

namespace redlab {
namespace {

// Box2D works in float; at arm scale (~1 m) its distances are good to about 1e-7 m.
constexpr double kFloat = 1e-5;
constexpr double kThickness = 0.02;

// Two revolute links of 0.5 m; at q = 0 they lie along x from (0, 0) to (1, 0).
ArmModel straightArm() {
  ArmModel arm;
  arm.name = "RR";
  arm.joints = {{JointType::Revolute, 0.5}, {JointType::Revolute, 0.5}};
  return arm;
}

// A disc whose body fills its surface of influence, so the geometry below has one radius.
Obstacle disc(double x, double y, double radius) {
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(x, y);
  obstacle.radius = radius;
  obstacle.bodyRadius = radius;
  return obstacle;
}

// Links of the given shape and thickness against the obstacles' bodies.
CollisionCheckOptions links(LinkShape shape, double thickness = kThickness) {
  CollisionCheckOptions options;
  options.linkThickness = thickness;
  options.shape = shape;
  return options;
}

TEST(CollisionCheck, ClearanceAboveAStraightLinkIsDistanceMinusRadii) {
  const ArmModel arm = straightArm();
  for (LinkShape shape : {LinkShape::Capsule, LinkShape::ThinBox}) {
    SCOPED_TRACE(shape == LinkShape::Capsule ? "capsule" : "thin box");
    const CollisionReport report =
        checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.25, 0.3, 0.1)}, links(shape));
    ASSERT_EQ(report.pairs.size(), 2u);
    const LinkObstacleContact& above = report.pairs[0];
    EXPECT_EQ(above.link, 0);
    EXPECT_EQ(above.obstacle, 0);
    EXPECT_FALSE(above.overlapping);
    EXPECT_NEAR(above.clearance, 0.3 - 0.1 - kThickness / 2, kFloat);
    EXPECT_NEAR(above.pointOnLink.x(), 0.25, kFloat);
    EXPECT_NEAR(above.pointOnLink.y(), kThickness / 2, kFloat);
    EXPECT_NEAR(above.pointOnObstacle.x(), 0.25, kFloat);
    EXPECT_NEAR(above.pointOnObstacle.y(), 0.2, kFloat);
    EXPECT_DOUBLE_EQ(above.obstacleBodyRadius, 0.1);
    EXPECT_DOUBLE_EQ(above.obstacleInfluenceRadius, 0.1);
    EXPECT_FALSE(report.anyOverlap);
    EXPECT_NEAR(report.minClearance, above.clearance, 1e-12);
    EXPECT_EQ(report.closestLink, 0);
    EXPECT_EQ(report.closestObstacle, 0);
  }
  // Link 2 starts at (0.5, 0): the circle is nearest to its rounded start (capsule) or to the
  // upper corner of its square start (box).
  const Eigen::Vector2d centre(0.25, 0.3);
  const double capsule = (centre - Eigen::Vector2d(0.5, 0.0)).norm() - 0.1 - kThickness / 2;
  const double box = (centre - Eigen::Vector2d(0.5, kThickness / 2)).norm() - 0.1;
  EXPECT_NEAR(
      checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.25, 0.3, 0.1)}).pairs[1].clearance,
      capsule, kFloat);
  EXPECT_NEAR(checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.25, 0.3, 0.1)},
                              links(LinkShape::ThinBox))
                  .pairs[1]
                  .clearance,
              box, kFloat);
}

TEST(CollisionCheck, ACircleOnTheLinkOverlaps) {
  const ArmModel arm = straightArm();
  for (LinkShape shape : {LinkShape::Capsule, LinkShape::ThinBox}) {
    SCOPED_TRACE(shape == LinkShape::Capsule ? "capsule" : "thin box");
    const CollisionReport on =
        checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.75, 0.0, 0.1)}, links(shape));
    EXPECT_TRUE(on.anyOverlap);
    EXPECT_FALSE(on.pairs[0].overlapping);  // link 1 ends at x = 0.5, the disc starts at 0.65
    EXPECT_TRUE(on.pairs[1].overlapping);
    EXPECT_EQ(on.pairs[1].clearance, 0.0);
    EXPECT_EQ(on.minClearance, 0.0);
    EXPECT_EQ(on.closestLink, 1);
    // Bodies touch when the centre is r + t/2 = 0.11 above the link: 5 mm inside and outside.
    EXPECT_TRUE(
        checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.75, 0.105, 0.1)}, links(shape))
            .anyOverlap);
    EXPECT_FALSE(
        checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.75, 0.115, 0.1)}, links(shape))
            .anyOverlap);
  }
}

TEST(CollisionCheck, LineVersusSoiFlagsEntryIntoTheSurfaceOfInfluence) {
  const ArmModel arm = straightArm();
  const CollisionCheckOptions line = CollisionCheckOptions::linkLineVersusSoi();
  EXPECT_TRUE(
      checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.3, 0.1499, 0.15)}, line).anyOverlap);
  const CollisionReport outside =
      checkCollisions(arm, Eigen::Vector2d::Zero(), {disc(0.3, 0.1501, 0.15)}, line);
  EXPECT_FALSE(outside.anyOverlap);
  EXPECT_NEAR(outside.minClearance, 1e-4, kFloat);
}

TEST(CollisionCheck, TheBodyIsTheObstaclesOwnRadiusOrRoLessTheLinkThickness) {
  // r_o - t (Sec. 2.4.2 adds the link thickness t to the enclosing circle), r_o / 2 for small
  // surfaces of influence, so the body stays a disc; continuous at r_o = 2 t.
  EXPECT_DOUBLE_EQ(defaultBodyRadius(0.15), 0.13);
  EXPECT_DOUBLE_EQ(defaultBodyRadius(0.2), 0.18);
  EXPECT_DOUBLE_EQ(defaultBodyRadius(2 * kDefaultLinkThickness), kDefaultLinkThickness);
  EXPECT_DOUBLE_EQ(defaultBodyRadius(0.03), 0.015);
  EXPECT_DOUBLE_EQ(kDefaultLinkThickness, CollisionCheckOptions{}.linkThickness);

  Obstacle derived;
  derived.centre = Eigen::Vector2d(0.25, 0.3);
  derived.radius = 0.2;
  Obstacle given = derived;
  given.bodyRadius = 0.09;
  const CollisionReport report =
      checkCollisions(straightArm(), Eigen::Vector2d::Zero(), {derived, given});
  EXPECT_DOUBLE_EQ(report.pairs[0].obstacleBodyRadius, 0.18);
  EXPECT_DOUBLE_EQ(report.pairs[0].obstacleInfluenceRadius, 0.2);
  EXPECT_NEAR(report.pairs[0].clearance, 0.3 - 0.18 - kThickness / 2, kFloat);
  EXPECT_DOUBLE_EQ(report.pairs[2].obstacleBodyRadius, 0.09);
  EXPECT_NEAR(report.pairs[2].clearance, 0.3 - 0.09 - kThickness / 2, kFloat);
  // The surface of influence ignores the body.
  CollisionCheckOptions soi;
  soi.obstacleDisc = ObstacleDisc::SurfaceOfInfluence;
  const CollisionReport influence =
      checkCollisions(straightArm(), Eigen::Vector2d::Zero(), {derived, given}, soi);
  EXPECT_DOUBLE_EQ(influence.pairs[0].obstacleBodyRadius, 0.2);
  EXPECT_DOUBLE_EQ(influence.pairs[2].obstacleBodyRadius, 0.2);
}

TEST(CollisionCheck, ZeroLengthLinkIsADisc) {
  // The PRR arm's first link has l1 = 0, so at q1 = 0 it is a point at the base.
  const ArmModel arm = prrArm();
  const Eigen::Vector3d q(0.0, 0.5 * kPi, 0.0);  // links 2-3 point up, away from y < 0
  for (LinkShape shape : {LinkShape::Capsule, LinkShape::ThinBox}) {
    SCOPED_TRACE(shape == LinkShape::Capsule ? "capsule" : "thin box");
    const CollisionReport below = checkCollisions(arm, q, {disc(0.0, -0.3, 0.1)}, links(shape));
    EXPECT_NEAR(below.pairs[0].clearance, 0.3 - 0.1 - kThickness / 2, kFloat);
    const CollisionReport onBase = checkCollisions(arm, q, {disc(0.0, -0.05, 0.1)}, links(shape));
    EXPECT_TRUE(onBase.pairs[0].overlapping);
    // A zero-thickness point link still gets a distance.
    EXPECT_NEAR(
        checkCollisions(arm, q, {disc(0.0, -0.3, 0.1)}, links(shape, 0.0)).pairs[0].clearance, 0.2,
        kFloat);
  }
}

TEST(CollisionCheck, EveryLinkIsCheckedWhateverTheObstacleGuards) {
  Obstacle obstacle = disc(0.25, 0.0, 0.1);
  obstacle.links = {1};  // the avoidance task would watch link 2 only
  const CollisionReport report =
      checkCollisions(straightArm(), Eigen::Vector2d::Zero(), {obstacle});
  ASSERT_EQ(report.pairs.size(), 2u);
  EXPECT_TRUE(report.pairs[0].overlapping);
  EXPECT_TRUE(report.anyOverlap);
}

TEST(CollisionCheck, PairsAreObstacleMajorAndTheCheckerReusesItsReport) {
  const ArmModel arm = straightArm();
  const std::vector<Obstacle> obstacles = {disc(0.25, 0.5, 0.1), disc(0.75, 0.2, 0.1)};
  CollisionChecker checker;
  CollisionReport report;
  checker.check(arm, Eigen::Vector2d::Zero(), obstacles, report);
  ASSERT_EQ(report.pairs.size(), 4u);
  for (int p = 0; p < 4; ++p) {
    EXPECT_EQ(report.pairs[p].obstacle, p / 2);
    EXPECT_EQ(report.pairs[p].link, p % 2);
  }
  EXPECT_EQ(report.closestObstacle, 1);
  EXPECT_EQ(report.closestLink, 1);
  EXPECT_NEAR(report.minClearance, 0.2 - 0.1 - kThickness / 2, kFloat);
  // A second check overwrites the first completely.
  checker.check(arm, Eigen::Vector2d::Zero(), {disc(0.25, 0.0, 0.1)}, report);
  EXPECT_EQ(report.pairs.size(), 2u);
  EXPECT_TRUE(report.anyOverlap);
  EXPECT_EQ(report.closestObstacle, 0);
  checker.check(arm, Eigen::Vector2d::Zero(), {}, report);
  EXPECT_TRUE(report.pairs.empty());
  EXPECT_FALSE(report.anyOverlap);
  EXPECT_EQ(report.closestLink, -1);
  EXPECT_TRUE(std::isinf(report.minClearance));
}

TEST(CollisionCheck, RejectsBadInput) {
  const ArmModel arm = straightArm();
  CollisionCheckOptions thin;
  thin.linkThickness = -0.01;
  EXPECT_THROW(CollisionChecker{thin}, std::invalid_argument);
  for (double body : {0.0, -0.05, 0.2, std::numeric_limits<double>::quiet_NaN()}) {
    Obstacle bad = disc(0.5, 0.5, 0.1);
    bad.bodyRadius = body;  // a body must be a disc inside its surface of influence
    EXPECT_THROW(checkCollisions(arm, Eigen::Vector2d::Zero(), {bad}), std::invalid_argument)
        << body;
    EXPECT_THROW(checkObstacles({bad}), std::invalid_argument) << body;
  }
  EXPECT_THROW(checkCollisions(arm, Eigen::Vector3d::Zero(), {disc(0.5, 0.5, 0.1)}),
               std::invalid_argument);
  EXPECT_THROW(checkCollisions(arm, Eigen::Vector2d::Zero(),
                               {disc(std::numeric_limits<double>::quiet_NaN(), 0.5, 0.1)}),
               std::invalid_argument);
}

// The avoidance task's clamped critical point is the analytic distance from the centre to the
// link segment; Box2D must find the same, less the radii.
TEST(CollisionCheck, AgreesWithTheAnalyticCriticalPointOnRandomArms) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const int n = 2 + static_cast<int>(seed % 5);
    const ArmModel arm = samples::randomArm(seed, n);
    std::mt19937 rng(seed);
    const Eigen::VectorXd q = samples::randomPosture(arm, rng);
    std::vector<Obstacle> obstacles;
    for (int o = 0; o < 4; ++o)
      obstacles.push_back(disc(samples::uniform(rng, -2.0, 2.0), samples::uniform(rng, -2.0, 2.0),
                               samples::uniform(rng, 0.05, 0.5)));
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", n = " << n);

    const CollisionReport line = checkCollisions(arm, q, obstacles, links(LinkShape::Capsule, 0));
    const CollisionReport capsule = checkCollisions(arm, q, obstacles, links(LinkShape::Capsule));
    const CollisionReport box = checkCollisions(arm, q, obstacles, links(LinkShape::ThinBox));
    for (std::size_t p = 0; p < line.pairs.size(); ++p) {
      const Obstacle& obstacle = obstacles[line.pairs[p].obstacle];
      const double gap =
          criticalPoint(arm, q, line.pairs[p].link, obstacle).distance - obstacle.radius;
      // Thickness 0: the same number, to float precision.
      EXPECT_NEAR(line.pairs[p].clearance, std::max(gap, 0.0), kFloat);
      EXPECT_EQ(line.pairs[p].overlapping, gap <= 0.0) << "gap " << gap;
      // A capsule's surface is exactly t/2 closer; a box's lies between the line and that.
      EXPECT_NEAR(capsule.pairs[p].clearance, std::max(gap - kThickness / 2, 0.0), kFloat);
      EXPECT_GE(box.pairs[p].clearance, capsule.pairs[p].clearance - kFloat);
      EXPECT_LE(box.pairs[p].clearance, line.pairs[p].clearance + kFloat);
    }
  }
}

TEST(CollisionTrajectory, ReportsEpisodesOfAMovingObstacle) {
  // The arm holds still along x; a disc of radius 0.1 starts 0.3 below link 1 and rises at
  // 0.1 m/s, so the capsule (t/2 = 0.01) is touched from t = 1.9 s until the disc has passed
  // (centre 0.11 above the link) at t = 4.1 s.
  const ArmModel arm = straightArm();
  TrajectoryResult run;
  const int steps = 61;  // t = 0, 0.1, ... 6 s
  run.history = TrajectoryHistory(2, 2, steps);
  for (int k = 0; k < steps; ++k)
    run.history.setTime(k, 0.1 * k);
  run.history.q().setZero();
  Obstacle rising = disc(0.25, -0.3, 0.1);
  rising.velocity = Eigen::Vector2d(0.0, 0.1);
  const RunCollisionSummary summary = checkTrajectory(arm, run, {rising});
  ASSERT_TRUE(summary.collided());
  // 1.9 s and 4.1 s are exact contact instants; keep away from them in float.
  EXPECT_GE(summary.firstCollidingStep, 19);
  EXPECT_LE(summary.firstCollidingStep, 20);
  EXPECT_GE(summary.lastCollidingStep, 40);
  EXPECT_LE(summary.lastCollidingStep, 41);
  ASSERT_EQ(summary.touches.size(), 1u);  // one episode, one pair
  EXPECT_EQ(summary.touches[0].link, 0);
  EXPECT_EQ(summary.touches[0].step, summary.firstCollidingStep);
  EXPECT_EQ(summary.touchCount, 1);
  EXPECT_DOUBLE_EQ(summary.touches[0].time, run.history.time(summary.touches[0].step));
  EXPECT_EQ(summary.minClearance, 0.0);
  EXPECT_EQ(summary.minClearanceStep, summary.firstCollidingStep);
}

// --- Example 2.9 with and without avoidance -----------------------------------------------

constexpr double kSoiRadius = 0.15;

// The book's obstacle, with the default body r_o - t unless another is given.
Obstacle example2_9Obstacle(std::optional<double> body = std::nullopt) {
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(0.6, 0.0);
  obstacle.radius = kSoiRadius;
  obstacle.bodyRadius = body;
  obstacle.links = {1};  // the book guards link 2 only
  return obstacle;
}

TrajectoryResult runExample2_9(Method method, std::shared_ptr<const AdditionalTask> avoidance) {
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.settings.method = method;
  problem.settings.lambda = 0.1;                           // DLS
  problem.settings.mainWeights = Eigen::Vector2d::Ones();  // configuration control, Eq. 2.121
  problem.settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
  if (avoidance)
    problem.tasks.push_back(std::move(avoidance));
  TrajectoryPlan plan;
  plan.initialPosture = Eigen::Vector3d(0.0, 0.5, 0.5);
  plan.target = Eigen::Vector2d(1.15, 0.15);
  plan.period = 10.0;
  plan.intervals = 1000;
  plan.deceleration = 3.0;
  // Without avoidance the method runs among the same obstacle and ignores it.
  TrajectoryResult run = runTrajectory(problem, plan, std::vector<Obstacle>{example2_9Obstacle()});
  EXPECT_FALSE(run.failed) << run.message;
  EXPECT_TRUE(run.reachedTarget);
  return run;
}

TrajectoryResult runWithAvoidance(CriticalPointRule rule) {
  return runExample2_9(Method::ConfigurationControl,
                       std::make_shared<ObstacleAvoidanceTask>(1000.0, rule));
}

// The two readings of "the thickness of the manipulator links should also be added to the
// radii" (Sec. 2.4.2), for capsules of thickness t around the links: the tight one adds t/2,
// so r_body = r_o - t/2 and the capsule touches the body exactly when the link line enters
// the SOI; the literal one adds the whole t, r_body = r_o - t, the default body.
Obstacle soiAddsHalfThickness() {
  return example2_9Obstacle(kSoiRadius - kThickness / 2);
}

Obstacle soiAddsThickness() {
  return example2_9Obstacle();
}

// Box2D's distance from the obstacle centre to the nearest link line over the run: line links
// against a body of 1 nm.
double closestApproach(const TrajectoryResult& run) {
  constexpr double kPoint = 1e-9;
  return checkTrajectory(prrArm(), run, {example2_9Obstacle(kPoint)}, links(LinkShape::Capsule, 0))
             .minClearance +
         kPoint;
}

int firstActiveStep(const TrajectoryResult& run) {
  for (int k = 0; k < run.size(); ++k)
    if (run.history.activeTaskBits(k) != 0)
      return k;
  return -1;
}

TEST(CollisionTrajectory, WithoutAvoidanceLinkTwoSweepsThroughTheObstacle) {
  // DLS alone drives the elbow x_3 from (0.44, 0.24) to (0.67, 0.01), so link 2 passes within
  // 7 mm of the centre (0.6, 0): the obstacle of Example 2.9 lies on the swept path as it is.
  const TrajectoryResult run = runExample2_9(Method::DampedLeastSquares, nullptr);
  const RunCollisionSummary summary = checkTrajectory(prrArm(), run, {soiAddsThickness()});
  ASSERT_TRUE(summary.collided());
  EXPECT_EQ(summary.lastCollidingStep, run.size() - 1);  // it ends inside, too
  EXPECT_EQ(summary.minClearance, 0.0);
  const bool linkTwoTouches =
      std::any_of(summary.touches.begin(), summary.touches.end(),
                  [](const RunCollisionSummary::Touch& touch) { return touch.link == 1; });
  EXPECT_TRUE(linkTwoTouches);
  // The depth, which Box2D's overlap test cannot give, from the point-obstacle distance; the
  // analytic critical point of link 2 at the same step agrees.
  EXPECT_LT(closestApproach(run), 0.01);
  EXPECT_NEAR(closestApproach(run),
              criticalPoint(prrArm(), run.finalPosture(), 1, example2_9Obstacle()).distance, 1e-3);
}

TEST(CollisionTrajectory, AvoidanceLetsTheLinksGrazeTheSoiButNotMore) {
  for (CriticalPointRule rule : {CriticalPointRule::ClampToLink, CriticalPointRule::InfiniteLine}) {
    const bool clamped = rule == CriticalPointRule::ClampToLink;
    SCOPED_TRACE(clamped ? "ClampToLink" : "InfiniteLine");
    const TrajectoryResult run = runWithAvoidance(rule);

    // The task switches on only once d_c < r_o and then holds d_c (Eq. 2.106), so the links
    // settle a fraction of a millimetre inside the SOI: against r_body = r_o - t/2 Box2D
    // reports contact from then to the end. Link 3, which the example does not guard, dips
    // in as well.
    const RunCollisionSummary tight = checkTrajectory(prrArm(), run, {soiAddsHalfThickness()});
    ASSERT_TRUE(tight.collided());
    EXPECT_EQ(tight.lastCollidingStep, run.size() - 1);
    if (clamped) {
      // The true segment distance is the task's own, so contact starts when the task does.
      EXPECT_EQ(tight.firstCollidingStep, firstActiveStep(run));
    } else {
      // The infinite line comes closer than the segment: the task starts well before contact.
      EXPECT_GT(tight.firstCollidingStep, firstActiveStep(run) + 100);
    }

    // How deep: under 2 mm (1.5 mm clamped, 0.9 mm infinite line), against 143 mm without
    // avoidance.
    EXPECT_GT(closestApproach(run), kSoiRadius - 0.002);
    EXPECT_LT(closestApproach(run), kSoiRadius);

    // With the literal reading (r_body = r_o - t) that leaves t/2 = 1 cm of the SOI as a
    // margin, no link touches the obstacle: about 8.5 mm (clamped) or 9.1 mm of clearance.
    const RunCollisionSummary literal = checkTrajectory(prrArm(), run, {soiAddsThickness()});
    EXPECT_FALSE(literal.collided());
    EXPECT_GT(literal.minClearance, 0.008);
    EXPECT_NEAR(literal.minClearance,
                closestApproach(run) - (kSoiRadius - kThickness) - kThickness / 2, kFloat);
  }
}

// The one definition of a contact (the default options against the default body), which the
// app, the CLI and compareVariants() share: Example 2.9 as the book runs it touches nothing,
// although its links spend most of the run inside the surface of influence; the same
// configuration control without the avoidance task drives link 2 into the body.
TEST(CollisionTrajectory, Example2_9TouchesNoBodyWithAvoidanceAndTheBodyWithout) {
  const std::vector<Obstacle> book = {example2_9Obstacle()};
  const TrajectoryResult avoiding = runWithAvoidance(CriticalPointRule::InfiniteLine);
  const RunCollisionSummary contacts = checkTrajectory(prrArm(), avoiding, book);
  EXPECT_FALSE(contacts.collided()) << contacts.collidingSteps << " steps";
  EXPECT_TRUE(contacts.touches.empty());
  EXPECT_GT(contacts.minClearance, 0.009);
  EXPECT_LT(contacts.minClearance, 0.01);  // the link's axis sits about 1 mm inside r_o
  const int inside = stepsInsideSurfaceOfInfluence(prrArm(), avoiding, book);
  EXPECT_GT(inside, 600);
  EXPECT_LT(inside, avoiding.size());

  const TrajectoryResult plain = runExample2_9(Method::ConfigurationControl, nullptr);
  const RunCollisionSummary hits = checkTrajectory(prrArm(), plain, book);
  ASSERT_TRUE(hits.collided());
  EXPECT_EQ(hits.minClearance, 0.0);
  ASSERT_FALSE(hits.touches.empty());
  EXPECT_EQ(hits.touches.front().link, 1);
  // Every step with a contact has a link inside the SOI, which encloses the body.
  EXPECT_GE(stepsInsideSurfaceOfInfluence(prrArm(), plain, book), hits.collidingSteps);
}

// Steps inside the SOI are the steps in which some link segment comes within r_o of the
// centre, which the clamped critical point (Eq. 2.99-2.102) measures analytically.
TEST(CollisionTrajectory, StepsInsideTheSoiAreThoseWithACriticalPointWithinRo) {
  const TrajectoryResult run = runExample2_9(Method::ConfigurationControl, nullptr);
  Obstacle wide = example2_9Obstacle();
  wide.radius = 0.2;  // wider than the book's, so every link takes part
  int analytic = 0;
  for (int k = 0; k < run.size(); ++k) {
    bool in = false;
    for (int link = 0; link < 3; ++link) {
      const double d = criticalPoint(prrArm(), run.history.q().col(k), link, wide).distance;
      ASSERT_GT(std::abs(d - wide.radius), kFloat) << "step " << k << " is too close to call";
      in = in || d < wide.radius;
    }
    analytic += in ? 1 : 0;
  }
  EXPECT_GT(analytic, 0);
  EXPECT_LT(analytic, run.size());
  EXPECT_EQ(stepsInsideSurfaceOfInfluence(prrArm(), run, {wide}), analytic);
}

// checkTrajectory() does not measure pairs whose bounding boxes lie further apart than the
// smallest clearance so far; its summary must equal that of measuring every pair at every
// sample with the one-posture check.
RunCollisionSummary measureEveryPair(const ArmModel& arm, const TrajectoryResult& run,
                                     const std::vector<Obstacle>& obstacles,
                                     const CollisionCheckOptions& options) {
  RunCollisionSummary summary;
  std::vector<bool> was(obstacles.size() * arm.dof(), false);
  for (int step = 0; step < run.size(); ++step) {
    std::vector<Obstacle> placed = obstacles;
    for (Obstacle& obstacle : placed)
      obstacle.centre += obstacle.velocity * run.history.time(step);
    const CollisionReport report = checkCollisions(arm, run.history.q().col(step), placed, options);
    if (report.anyOverlap) {
      ++summary.collidingSteps;
      if (summary.firstCollidingStep < 0)
        summary.firstCollidingStep = step;
      summary.lastCollidingStep = step;
    }
    for (std::size_t p = 0; p < report.pairs.size(); ++p) {
      const LinkObstacleContact& pair = report.pairs[p];
      if (pair.overlapping && !was[p]) {
        summary.touches.push_back({step, pair.link, pair.obstacle, run.history.time(step)});
        ++summary.touchCount;
      }
      was[p] = pair.overlapping;
    }
    if (report.minClearance < summary.minClearance) {
      summary.minClearance = report.minClearance;
      summary.minClearanceStep = step;
    }
  }
  return summary;
}

void expectSameSummary(const RunCollisionSummary& pruned, const RunCollisionSummary& full) {
  EXPECT_EQ(pruned.collidingSteps, full.collidingSteps);
  EXPECT_EQ(pruned.firstCollidingStep, full.firstCollidingStep);
  EXPECT_EQ(pruned.lastCollidingStep, full.lastCollidingStep);
  EXPECT_EQ(pruned.touchCount, full.touchCount);
  ASSERT_EQ(pruned.touches.size(), full.touches.size());
  for (std::size_t i = 0; i < full.touches.size(); ++i) {
    EXPECT_EQ(pruned.touches[i].step, full.touches[i].step);
    EXPECT_EQ(pruned.touches[i].link, full.touches[i].link);
    EXPECT_EQ(pruned.touches[i].obstacle, full.touches[i].obstacle);
  }
  // The run's check starts GJK from the previous sample's simplex; in float that may end a
  // few ulps away from a cold start.
  EXPECT_NEAR(pruned.minClearance, full.minClearance, kFloat);
  if (full.minClearance > kFloat) {
    EXPECT_EQ(pruned.minClearanceStep, full.minClearanceStep);
  }
}

TEST(CollisionTrajectory, SkippingDistantPairsChangesNoVerdict) {
  const TrajectoryResult avoiding = runWithAvoidance(CriticalPointRule::ClampToLink);
  const TrajectoryResult sweeping = runExample2_9(Method::DampedLeastSquares, nullptr);
  // Three obstacles: the book's, one the arm passes at a few centimetres and one moving.
  Obstacle passing = disc(0.9, 0.45, 0.08);
  Obstacle moving = disc(0.2, -0.6, 0.1);
  moving.velocity = Eigen::Vector2d(0.02, 0.06);
  int collidingCases = 0;
  for (const TrajectoryResult* run : {&avoiding, &sweeping}) {
    for (const Obstacle& book : {soiAddsHalfThickness(), soiAddsThickness()}) {
      const std::vector<Obstacle> obstacles = {book, passing, moving};
      for (const CollisionCheckOptions& options :
           {CollisionCheckOptions{}, links(LinkShape::ThinBox),
            CollisionCheckOptions::linkLineVersusSoi()}) {
        const RunCollisionSummary pruned = checkTrajectory(prrArm(), *run, obstacles, options);
        const RunCollisionSummary full = measureEveryPair(prrArm(), *run, obstacles, options);
        expectSameSummary(pruned, full);
        collidingCases += full.collided();
      }
    }
    // Far away, nothing touches and the minimum is still the true one.
    const std::vector<Obstacle> far = {disc(3.0, 3.0, 0.2), disc(-2.0, 1.0, 0.1)};
    const RunCollisionSummary pruned = checkTrajectory(prrArm(), *run, far);
    const RunCollisionSummary full = measureEveryPair(prrArm(), *run, far, {});
    EXPECT_FALSE(full.collided());
    EXPECT_GT(full.minClearance, 1.0);
    expectSameSummary(pruned, full);
  }
  EXPECT_GT(collidingCases, 0);  // verdicts with contacts were compared, too
}

}  // namespace
}  // namespace redlab
