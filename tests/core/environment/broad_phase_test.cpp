// The broad phase on its own: conservative against the exact segment-to-disc distance, sparing
// the far obstacles, following obstacles that move, and reusing its storage.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "redlab/environment/broad_phase.h"

namespace redlab {
namespace {

// Distance from p to the segment a b, computed apart from the code under test.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double squared = ab.squaredNorm();
  const double t = squared > 0.0 ? std::clamp((p - a).dot(ab) / squared, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

std::vector<Obstacle> randomObstacles(std::mt19937& rng, int count, double spread) {
  std::uniform_real_distribution<double> where(-spread, spread);
  std::uniform_real_distribution<double> size(0.01, 0.3);
  std::vector<Obstacle> obstacles(static_cast<std::size_t>(count));
  for (Obstacle& o : obstacles) {
    o.centre = Eigen::Vector2d(where(rng), where(rng));
    o.radius = size(rng);
  }
  return obstacles;
}

bool listed(const std::vector<int>& found, int index) {
  return std::binary_search(found.begin(), found.end(), index);
}

TEST(ObstacleBroadPhase, ListsEveryObstacleWithinReachOfTheSegment) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> where(-3.0, 3.0);
  std::uniform_real_distribution<double> reachOf(0.0, 0.2);
  const std::vector<Obstacle> obstacles = randomObstacles(rng, 200, 3.0);
  ObstacleBroadPhase broadPhase;
  broadPhase.update(obstacles);
  ASSERT_EQ(broadPhase.size(), 200);
  int within = 0;
  int spared = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE(trial);
    const Eigen::Vector2d a(where(rng), where(rng));
    // Short links, as an arm has, and now and then a point (a retracted prismatic link).
    const Eigen::Vector2d b =
        trial % 10 == 0 ? a : Eigen::Vector2d(a + 0.3 * Eigen::Vector2d(where(rng), where(rng)));
    const double reach = reachOf(rng);
    const std::vector<int>& found = broadPhase.nearSegment(a, b, reach);
    ASSERT_TRUE(std::is_sorted(found.begin(), found.end()));
    ASSERT_TRUE(std::adjacent_find(found.begin(), found.end()) == found.end());
    for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
      const double gap = segmentDistance(obstacles[o].centre, a, b) - obstacles[o].radius;
      if (gap <= reach) {
        ++within;
        EXPECT_TRUE(listed(found, o)) << "obstacle " << o << " is " << gap << " m away";
      } else if (!listed(found, o)) {
        ++spared;
      }
    }
  }
  // Real work was checked, and the index does prune: most far obstacles are not listed.
  EXPECT_GT(within, 200);
  EXPECT_GT(spared, 500 * 150);
}

TEST(ObstacleBroadPhase, ATouchingDiscIsListedAndAFarOneIsNot) {
  std::vector<Obstacle> obstacles(2);
  obstacles[0].centre = Eigen::Vector2d(0.5, 0.1);  // exactly r_o from the segment
  obstacles[0].radius = 0.1;
  obstacles[1].centre = Eigen::Vector2d(5.0, 5.0);
  obstacles[1].radius = 0.1;
  ObstacleBroadPhase broadPhase;
  broadPhase.update(obstacles);
  const std::vector<int>& found =
      broadPhase.nearSegment(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0), 0.0);
  EXPECT_EQ(found, std::vector<int>{0});
}

TEST(ObstacleBroadPhase, FollowsObstaclesThatMoveAndGrow) {
  std::vector<Obstacle> obstacles(3);
  for (int o = 0; o < 3; ++o) {
    obstacles[o].centre = Eigen::Vector2d(10.0 * (o + 1), 0.0);
    obstacles[o].radius = 0.1;
  }
  ObstacleBroadPhase broadPhase;
  broadPhase.update(obstacles);
  const Eigen::Vector2d a(0.0, 0.0);
  const Eigen::Vector2d b(1.0, 0.0);
  EXPECT_TRUE(broadPhase.nearSegment(a, b, 0.0).empty());

  obstacles[1].centre = Eigen::Vector2d(0.5, 0.05);  // moved onto the link
  broadPhase.update(obstacles);
  EXPECT_EQ(broadPhase.nearSegment(a, b, 0.0), std::vector<int>{1});

  obstacles[1].centre = Eigen::Vector2d(-20.0, 0.0);  // and far away again
  obstacles[2].radius = 29.5;                         // while another grows over the link
  broadPhase.update(obstacles);
  EXPECT_EQ(broadPhase.nearSegment(a, b, 0.0), std::vector<int>{2});

  obstacles.push_back(obstacles[1]);
  obstacles.back().centre = Eigen::Vector2d(1.0, 0.0);  // a new obstacle rebuilds the index
  broadPhase.update(obstacles);
  EXPECT_EQ(broadPhase.size(), 4);
  EXPECT_EQ(broadPhase.nearSegment(a, b, 0.0), (std::vector<int>{2, 3}));
}

TEST(ObstacleBroadPhase, AnInfiniteReachListsEveryObstacle) {
  std::mt19937 rng(3);
  const std::vector<Obstacle> obstacles = randomObstacles(rng, 20, 100.0);
  ObstacleBroadPhase broadPhase;
  broadPhase.update(obstacles);
  const std::vector<int>& found = broadPhase.nearSegment(
      Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitX(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(found.size(), obstacles.size());
}

TEST(ObstacleBroadPhase, ACopyIsAnEmptyIndexThatFillsOnUpdate) {
  std::vector<Obstacle> obstacles(1);
  obstacles[0].centre = Eigen::Vector2d(0.5, 0.0);
  ObstacleBroadPhase broadPhase;
  broadPhase.update(obstacles);
  ObstacleBroadPhase copy(broadPhase);
  EXPECT_EQ(copy.size(), 0);
  copy.update(obstacles);
  EXPECT_EQ(copy.nearSegment(Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitX(), 0.0),
            std::vector<int>{0});
  ObstacleBroadPhase moved(std::move(copy));
  EXPECT_EQ(moved.size(), 1);
}

}  // namespace
}  // namespace redlab
