// A path made in the app: a mouse stroke thinned to a polyline (path_simplification.h), and the
// path edit through the session (checked as a file's path, the shown run run again along it,
// the scene saved and read back with it).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/path_simplification.h"
#include "sample_arms.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

// Largest distance from any stroke point to the thinned polyline.
double worstDeviation(const std::vector<Eigen::Vector2d>& stroke,
                      const std::vector<Eigen::Vector2d>& thinned) {
  double worst = 0.0;
  for (const Eigen::Vector2d& p : stroke) {
    double nearest = INFINITY;
    for (std::size_t s = 0; s + 1 < thinned.size(); ++s) {
      const Eigen::Vector2d a = thinned[s], ab = thinned[s + 1] - a;
      const double along = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (p - (a + along * ab)).norm());
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

std::vector<Eigen::Vector2d> wavyStroke(int count) {
  std::vector<Eigen::Vector2d> stroke;
  for (int i = 0; i < count; ++i) {
    const double s = static_cast<double>(i) / (count - 1);
    stroke.emplace_back(0.2 + 0.8 * s, 0.3 + 0.15 * std::sin(6.0 * kPi * s));
  }
  return stroke;
}

TEST(StrokeSimplification, AStraightStrokeKeepsItsEndsOnly) {
  std::vector<Eigen::Vector2d> stroke;
  for (int i = 0; i <= 500; ++i)
    stroke.emplace_back(0.1 + 0.001 * i, 0.2 + 0.0005 * i);
  const auto thinned = simplifyStroke(stroke, kMaxDrawnPathPoints, 1e-4);
  ASSERT_EQ(thinned.size(), 2u);
  EXPECT_EQ(thinned.front(), stroke.front());
  EXPECT_EQ(thinned.back(), stroke.back());
}

TEST(StrokeSimplification, AWavyStrokeStaysWithinTheToleranceOrTheBound) {
  const std::vector<Eigen::Vector2d> stroke = wavyStroke(2000);
  // A loose tolerance: met with few points.
  const auto loose = simplifyStroke(stroke, kMaxDrawnPathPoints, 5e-3);
  EXPECT_LT(loose.size(), 64u);
  EXPECT_GE(loose.size(), 8u);  // three periods of a sine need more than a handful of corners
  EXPECT_LE(worstDeviation(stroke, loose), 5e-3 + 1e-12);
  // A tolerance no 64 points can meet: the bound holds and the deviation still shrinks.
  const auto tight = simplifyStroke(stroke, kMaxDrawnPathPoints, 1e-9);
  EXPECT_EQ(tight.size(), 64u);
  EXPECT_LT(worstDeviation(stroke, tight), worstDeviation(stroke, loose));
  EXPECT_EQ(tight.front(), stroke.front());
  EXPECT_EQ(tight.back(), stroke.back());
  // Its points are points of the stroke, in the stroke's order.
  std::size_t from = 0;
  for (const Eigen::Vector2d& p : tight) {
    while (from < stroke.size() && stroke[from] != p)
      ++from;
    ASSERT_LT(from, stroke.size());
  }
}

TEST(StrokeSimplification, RepeatedPointsMergeAndTinyStrokesComeBackAsTheyAre) {
  const Eigen::Vector2d a(0.3, 0.4), b(0.5, 0.4);
  EXPECT_EQ(simplifyStroke({a, a, a}, 64, 1e-3).size(), 1u);
  EXPECT_EQ(simplifyStroke({a, a, b, b}, 64, 1e-3).size(), 2u);
  EXPECT_TRUE(simplifyStroke({}, 64, 1e-3).empty());
  EXPECT_THROW(simplifyStroke({a, b}, 1, 1e-3), std::invalid_argument);
}

// A polyline path through `points` after x_1.
TrajectoryPath through(std::vector<Eigen::Vector2d> points) {
  return TrajectoryPath{PathType::Polyline, std::move(points)};
}

TEST(PathEdit, APolylineIsRunAlongAndSavedWithTheScene) {
  LabSession session;  // the PRR arm of the book
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  const Eigen::Vector2d start =
      forwardKinematics(session.model(), session.posture(), TaskSpace::Position).head<2>();
  const TrajectoryPath path = through({{0.9, 0.6}, {0.7, 0.9}});
  const EditOutcome outcome = session.apply(edit::SetPath{path});
  ASSERT_TRUE(outcome.ok()) << outcome.error;
  EXPECT_EQ(outcome.undoText, "Change path");
  // The shown run was run again along the path, from the same start.
  ASSERT_TRUE(session.trajectory().has_value());
  // Not an error: a path is followed with a lag; the status gives the largest path error.
  EXPECT_FALSE(session.statusIsError()) << session.status();
  const RunMessage* plan = testing::said(session, RunMessageId::PathPlan);
  ASSERT_NE(plan, nullptr);
  EXPECT_EQ(plan->text(3), "polyline");
  EXPECT_EQ(plan->number(4), 10.0);
  ASSERT_GE(session.runSummary().size(), 2u);
  EXPECT_EQ(session.runSummary()[1].id, RunMessageId::PathFollowed);
  ASSERT_EQ(session.plannedPath().size(), 3u);
  EXPECT_LT((session.plannedPath()[0] - start).norm(), 1e-12);
  const Eigen::VectorXd last = session.trajectory()->finalPosture();
  EXPECT_LT(
      (forwardKinematics(session.model(), last, TaskSpace::Position) - Eigen::Vector2d(0.7, 0.9))
          .norm(),
      1e-2);
  // Saved and read back, the scene keeps the path.
  const Scenario saved = session.currentScenario();
  const Scenario reread = parseScenario(toJson(saved), "<saved>");
  EXPECT_EQ(reread.plan.path.type, PathType::Polyline);
  ASSERT_EQ(reread.plan.path.points.size(), 2u);
  EXPECT_EQ(reread.plan.path.points[1], Eigen::Vector2d(0.7, 0.9));
  // Closed back onto x_1, the path is one cycle and the status gives the drift of q.
  ASSERT_TRUE(session.apply(edit::SetPath{through({{0.9, 0.6}, {0.7, 0.9}, start})}).ok());
  const RunMessage* drift = testing::said(session, RunMessageId::ClosedPathDrift);
  ASSERT_NE(drift, nullptr);
  const double expected =
      (session.trajectory()->finalPosture() - session.trajectory()->history.q().col(0)).norm();
  EXPECT_DOUBLE_EQ(drift->number(0), expected);
  // And back to the straight line.
  ASSERT_TRUE(session.apply(edit::SetPath{TrajectoryPath{}}).ok());
  EXPECT_TRUE(session.plannedPath().empty());
}

TEST(PathEdit, APathTheFileWouldRefuseIsRefusedNamingTheField) {
  LabSession session;
  const Scenario before = session.currentScenario();
  auto refusal = [&](const TrajectoryPath& path) {
    const EditOutcome outcome = session.apply(edit::SetPath{path});
    EXPECT_FALSE(outcome.ok());
    EXPECT_TRUE(sameScenario(session.currentScenario(), before));
    return outcome.error;
  };
  EXPECT_EQ(refusal(through({{0.9, 0.6}, {5.0, 5.0}})).rfind("path.points[1]: ", 0), 0u);
  EXPECT_EQ(refusal(through({})).rfind("path.points: ", 0), 0u);
  TrajectoryPath circle;
  circle.type = PathType::Circle;
  circle.centre = Eigen::Vector2d(4.0, 0.0);  // the far side leaves the reach
  EXPECT_EQ(refusal(circle).rfind("path.centre: ", 0), 0u);
  circle.centre = Eigen::Vector2d(0.6, 0.5);
  // N = 1000 is no multiple of K = 7: the app rounds N up (a file refuses it instead).
  circle.cycles = 7;
  const SceneSnapshot unrounded = session.snapshot();
  ASSERT_TRUE(session.apply(edit::SetPath{circle}).ok());
  EXPECT_EQ(session.scenario().plan.intervals % 7, 0);
  EXPECT_LT(session.scenario().plan.intervals, before.plan.intervals + 7);
  ASSERT_TRUE(session.restore(unrounded).empty());
  circle.cycles = 0;
  EXPECT_EQ(refusal(circle).rfind("path.cycles: ", 0), 0u);
  // An orientation task beside the position task is no obstacle to a path.
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Orientation, true}).ok());
  EXPECT_TRUE(session.apply(edit::SetPath{through({{0.9, 0.6}})}).ok());
  // A pose as the main task (m = 3) has no path other than the line, as in a file.
  Scenario pose = session.currentScenario();
  pose.problem.space = TaskSpace::PositionOrientation;
  const auto issue = findScenarioPathIssue(pose, through({{0.9, 0.6}}), session.posture());
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->field, "path");
  EXPECT_FALSE(findScenarioPathIssue(pose, TrajectoryPath{}, session.posture()).has_value());
}

TEST(PathEdit, ACircleAroundTheCyclicSceneRunsItsCycles) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("cyclic-repeatability")}).ok());
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  TrajectoryPath path = session.scenario().plan.path;
  ASSERT_EQ(path.type, PathType::Circle);
  path.centre += Eigen::Vector2d(0.02, -0.01);  // a centre dragged a little
  ASSERT_TRUE(session.apply(edit::SetPath{path}).ok());
  EXPECT_EQ(session.cyclePostures().size(), static_cast<std::size_t>(path.cycles));
  EXPECT_EQ(session.scenario().plan.path.centre, path.centre);
}

}  // namespace
}  // namespace redlab
