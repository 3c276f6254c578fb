// Scenario files: the shipped examples reproduce the book, the problem files reach their
// targets, toJson() round-trips, and every kind of bad input is rejected with a message that
// names the source and the field.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::kPrinted;  // "to 4 decimals"

using samples::shipped;

void expectPrinted(const Eigen::VectorXd& actual, const std::vector<double>& printed) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(printed.size()));
  int i = 0;
  for (double value : printed) {
    EXPECT_NEAR(actual[i], value, kPrinted) << "entry " << i + 1;
    ++i;
  }
}

// -- the book's examples --------------------------------------------------------------------

struct BookExample {
  const char* name;
  std::vector<double> finalPosture;
  std::vector<double> target;
};

void PrintTo(const BookExample& example, std::ostream* out) {
  *out << example.name;
}

class ScenarioExamples : public ::testing::TestWithParam<BookExample> {};

TEST_P(ScenarioExamples, ReproduceTheBooksFinalPosture) {
  const BookExample& example = GetParam();
  const Scenario scenario = shipped(example.name);
  EXPECT_TRUE(scenario.warnings.empty()) << scenario.warnings.front();
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrinted(result.finalPosture(), example.finalPosture);
  expectPrinted(result.last().x, example.target);
}

INSTANTIATE_TEST_SUITE_P(
    ScenarioBook, ScenarioExamples,
    ::testing::Values(BookExample{"example-2.6", {0.2830, 0.2040, 0.0979}, {1.25, 0.25}},
                      BookExample{"example-2.7", {0.2962, 0.0887, 0.3353}, {1.25, 0.25}},
                      BookExample{"example-2.8", {0.3116, 0.0193, 0.4821}, {1.25, 0.25}},
                      BookExample{"example-2.9", {0.1841, 0.3668, -0.4254}, {1.15, 0.15}}),
    [](const auto& info) {
      std::string name = info.param.name;
      std::replace_if(
          name.begin(), name.end(),
          [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
      return name;
    });

// -- the chapter's problems -----------------------------------------------------------------

// Problem 2.6 prints tau_3 = -0.02 m; the file keeps the book's number and the reader warns.
// The book prints tau3 = -0.02 m; the files store the width 0.02 m (erratum T11) and load
// without a warning.
void expectSlideBufferOfTheBook(const Scenario& scenario) {
  EXPECT_TRUE(scenario.warnings.empty()) << scenario.warnings.front();
  ASSERT_TRUE(scenario.problem.model.joints[2].limits);
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[2].limits->buffer, 0.02);
}

struct Excursion {
  double lowest{1e300};
  double highest{-1e300};
};

Excursion jointExcursion(const TrajectoryResult& result, int joint) {
  return {result.history.q().row(joint).minCoeff(), result.history.q().row(joint).maxCoeff()};
}

// Smallest distance from the obstacle centre to any guarded link over the run: the link
// segment's clamped critical point, i.e. the true distance to the link line segment.
double closestGuardedLink(const Scenario& scenario, const TrajectoryResult& result,
                          const Obstacle& obstacle) {
  double closest = 1e300;
  for (int k = 0; k < result.size(); ++k)
    for (int link = 0; link < scenario.problem.model.dof(); ++link)
      if (obstacle.guards(link))
        closest = std::min(closest, criticalPoint(scenario.problem.model, result.history.q().col(k),
                                                  link, obstacle, CriticalPointRule::ClampToLink)
                                        .distance);
  return closest;
}

int stepsWithActiveTasks(const TrajectoryResult& result) {
  int steps = 0;
  for (int k = 0; k < result.size(); ++k)
    steps += result.history.activeTaskBits(k) != 0 ? 1 : 0;
  return steps;
}

TEST(ScenarioProblems, Problem2_6aInequalityConstraintsKeepTheSlideInItsRange) {
  const Scenario scenario = shipped("problem-2.6a");
  expectSlideBufferOfTheBook(scenario);
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrinted(result.last().x, {1.78, 1.42});
  // The part-time task is soft: the slide enters the buffer [0.28, 0.3] but not past q3max.
  const Excursion q3 = jointExcursion(result, 2);
  EXPECT_GE(q3.lowest, -0.3);
  EXPECT_LE(q3.highest, 0.3);
  EXPECT_GT(q3.highest, 0.28);  // it did work inside the buffer
}

TEST(ScenarioProblems, Problem2_6bKinematicOptimizationKeepsTheSlideInItsRange) {
  const Scenario scenario = shipped("problem-2.6b");
  expectSlideBufferOfTheBook(scenario);
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrinted(result.last().x, {1.78, 1.42});
  const Excursion q3 = jointExcursion(result, 2);
  EXPECT_GE(q3.lowest, -0.3);
  EXPECT_LE(q3.highest, 0.3);
}

TEST(ScenarioProblems, Problem2_7GuardedLinksKeepClearOfTheObstacle) {
  const Scenario scenario = shipped("problem-2.7");
  EXPECT_TRUE(scenario.warnings.empty());
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrinted(result.last().x, {2.0, 0.0});
  ASSERT_EQ(scenario.obstacles.size(), 1u);
  const Obstacle& obstacle = scenario.obstacles[0];
  // Stretched along x at the target, links 2 and 3 would pass through the centre; the arm
  // bends and keeps every link outside the SOI, close to its edge (0.156 m vs r = 0.15 m),
  // so with the problem's numbers the task never has to switch on (see the description).
  const double closest = closestGuardedLink(scenario, result, obstacle);
  EXPECT_GT(closest, 0.0);
  EXPECT_GT(closest, obstacle.radius);
  EXPECT_LT(closest, obstacle.radius + 0.01);
  EXPECT_EQ(stepsWithActiveTasks(result), 0);
  // What `redundancy-cli run problem-2.7` reports, as the description says: no link inside
  // the surface of influence, and none touching the obstacle's body (r_o - 0.02 m).
  EXPECT_EQ(stepsInsideSurfaceOfInfluence(scenario.problem.model, result, scenario.obstacles), 0);
  const RunCollisionSummary contacts =
      checkTrajectory(scenario.problem.model, result, scenario.obstacles);
  EXPECT_FALSE(contacts.collided()) << contacts.collidingSteps << " steps";
  EXPECT_GT(contacts.minClearance, 0.01);
}

TEST(ScenarioProblems, Problem2_7WithALargerObstacleTheTaskActs) {
  // What the description suggests trying: r = 0.25 m switches the task on.
  Scenario scenario = shipped("problem-2.7");
  scenario.obstacles[0].radius = 0.25;
  rebuildScenarioProblem(scenario);
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  EXPECT_GT(stepsWithActiveTasks(result), 100);
  // Configuration control is a trade-off, so the link may dip slightly into the SOI.
  EXPECT_GT(closestGuardedLink(scenario, result, scenario.obstacles[0]), 0.24);
}

// -- shipped files ----------------------------------------------------------------------------

const std::vector<std::string>& kShipped = samples::kShippedScenarios;

TEST(ScenarioFiles, EveryShippedFileIsListedNamedAfterItselfAndDescribed) {
  const std::vector<std::string> files = listScenarioFiles();
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const std::string path = findScenario(name);
    EXPECT_NE(std::find(files.begin(), files.end(), path), files.end());
    const Scenario scenario = loadScenarioFile(path);
    EXPECT_EQ(scenario.name, name);
    EXPECT_FALSE(scenario.title.empty());
    EXPECT_GT(scenario.description.size(), 100u);
    // A shipped scene loads silently: a lecturer should never see a warning for our own file
    // (Problem 2.6's printed negative buffer is stored as its width, erratum T11).
    for (const std::string& warning : scenario.warnings)
      ADD_FAILURE() << warning;
  }
}

// The velocity-level files resolve, through the same path the app uses (resolveRates with the
// file's method and tasks), to the joint rates the book prints.
TEST(ScenarioFiles, VelocityExercisesGiveTheBooksJointRates) {
  struct Case {
    const char* name;
    std::vector<double> printed;
    const char* equation;
  };
  const Case cases[] = {
      {"example-2.2a", {0.4466, 0.0319, -0.1511}, "2.25"},
      {"example-2.3", {0.6174, -0.0701, 0.3319}, "2.42 (erratum E4)"},
      {"example-2.4a", {0.4379, 0.0239, -0.1498}, "2.50"},
      {"example-2.4b", {0.2212, -0.2212, -0.1106}, "2.53"},
      {"example-2.5a", {0.5764, -0.0283, 0.2338}, "2.61"},
      {"example-2.5b", {0.5669, -0.0373, 0.2461}, "2.64"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.name) + ", Eq. " + c.equation);
    const Scenario scenario = shipped(c.name);
    ASSERT_TRUE(scenario.velocity.has_value());
    VelocityResolver resolver(scenario.problem.settings);
    RateStep step;
    resolveRates(scenario.problem, scenario.obstacles, resolver, scenario.plan.initialPosture,
                 scenario.velocity->taskRate, step);
    ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(step.resolution.jointRates[i], c.printed[i], 5e-5 + 1e-12) << "entry " << i;
  }
  // Example 2.2 (b): the row-rank inverse fails at the singular posture; the SVD pseudo-inverse
  // gives Eq. 2.32.
  Scenario singular = shipped("example-2.2b");
  VelocityResolver rowRank(singular.problem.settings);
  RateStep step;
  resolveRates(singular.problem, singular.obstacles, rowRank, singular.plan.initialPosture,
               singular.velocity->taskRate, step);
  EXPECT_FALSE(step.resolution.ok());
  singular.problem.settings.method = Method::PseudoInverse;
  VelocityResolver pinv(singular.problem.settings);
  resolveRates(singular.problem, singular.obstacles, pinv, singular.plan.initialPosture,
               singular.velocity->taskRate, step);
  ASSERT_TRUE(step.resolution.ok());
  const double printed[] = {0.2222, -0.2222, -0.1111};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(step.resolution.jointRates[i], printed[i], 5e-5 + 1e-12);
}

TEST(ScenarioFiles, FindScenarioAcceptsNamesFileNamesAndPaths) {
  const std::string path = findScenario("example-2.6");
  EXPECT_EQ(std::filesystem::path(path).filename(), "example-2.6.json");
  EXPECT_EQ(findScenario("example-2.6.json"), path);
  EXPECT_EQ(findScenario(path), path);
  try {
    findScenario("no-such-example");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("no-such-example"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("REDLAB_SCENARIOS"), std::string::npos);
  }
}

TEST(ScenarioFiles, EnvironmentVariableReplacesTheSearchPath) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "redlab-scenario-test-search";
  std::filesystem::create_directories(dir);
  {
    std::ofstream out(dir / "example-2.6.json");
    out << toJson(shipped("example-2.6"));
  }
  ::setenv("REDLAB_SCENARIOS", dir.c_str(), 1);
  const std::vector<std::string> paths = scenarioSearchPaths();
  const std::string found = findScenario("example-2.6");
  const std::vector<std::string> files = listScenarioFiles();
  bool missing = false;
  try {
    findScenario("example-2.7");
  } catch (const ScenarioError&) {
    missing = true;
  }
  ::unsetenv("REDLAB_SCENARIOS");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0], dir.string());
  EXPECT_EQ(found, (dir / "example-2.6.json").string());
  EXPECT_EQ(files.size(), 1u);
  EXPECT_TRUE(missing);
}

TEST(ScenarioFiles, UnreadableFileNamesThePath) {
  try {
    loadScenarioFile("/nonexistent/scenario.json");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.source(), "/nonexistent/scenario.json");
    EXPECT_NE(std::string(error.what()).find("/nonexistent/scenario.json"), std::string::npos);
  }
}

// -- round trip -----------------------------------------------------------------------------

void expectSameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << what << " entry " << i;
}

void expectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.description, b.description);
  const ArmModel& x = a.problem.model;
  const ArmModel& y = b.problem.model;
  EXPECT_EQ(x.name, y.name);
  ASSERT_EQ(x.dof(), y.dof());
  for (int i = 0; i < x.dof(); ++i) {
    EXPECT_EQ(x.joints[i].type, y.joints[i].type);
    EXPECT_EQ(x.joints[i].length, y.joints[i].length);
    ASSERT_EQ(x.joints[i].limits.has_value(), y.joints[i].limits.has_value());
    if (x.joints[i].limits) {
      EXPECT_EQ(x.joints[i].limits->lower, y.joints[i].limits->lower);
      EXPECT_EQ(x.joints[i].limits->upper, y.joints[i].limits->upper);
      EXPECT_EQ(x.joints[i].limits->buffer, y.joints[i].limits->buffer);
    }
  }
  EXPECT_EQ(a.problem.space, b.problem.space);
  const ResolverSettings& s = a.problem.settings;
  const ResolverSettings& t = b.problem.settings;
  EXPECT_EQ(s.method, t.method);
  EXPECT_EQ(s.lambda, t.lambda);
  EXPECT_EQ(s.nullSpaceLambda, t.nullSpaceLambda);
  EXPECT_EQ(s.rankTolerance, t.rankTolerance);
  expectSameVector(s.mainWeights, t.mainWeights, "main weights");
  expectSameVector(s.dampingWeights, t.dampingWeights, "damping weights");
  expectSameVector(a.plan.initialPosture, b.plan.initialPosture, "initial posture");
  expectSameVector(a.plan.target, b.plan.target, "target");
  EXPECT_EQ(a.plan.period, b.plan.period);
  EXPECT_EQ(a.plan.intervals, b.plan.intervals);
  EXPECT_EQ(a.plan.deceleration, b.plan.deceleration);
  EXPECT_EQ(a.plan.integrator, b.plan.integrator);
  EXPECT_EQ(a.plan.reachTolerance, b.plan.reachTolerance);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].centre, b.obstacles[i].centre);
    EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
    EXPECT_EQ(a.obstacles[i].velocity, b.obstacles[i].velocity);
    EXPECT_EQ(a.obstacles[i].links, b.obstacles[i].links);
    EXPECT_EQ(a.obstacles[i].bodyRadius, b.obstacles[i].bodyRadius);
  }
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].type, b.tasks[i].type);
    EXPECT_EQ(a.tasks[i].rate, b.tasks[i].rate);
    EXPECT_EQ(a.tasks[i].weight, b.tasks[i].weight);
    expectSameVector(a.tasks[i].rates, b.tasks[i].rates, "task rates");
    expectSameVector(a.tasks[i].weights, b.tasks[i].weights, "task weights");
    EXPECT_EQ(a.tasks[i].w0, b.tasks[i].w0);
    EXPECT_EQ(a.tasks[i].criticalPoint, b.tasks[i].criticalPoint);
    EXPECT_EQ(a.tasks[i].recoveryGain, b.tasks[i].recoveryGain);
  }
  ASSERT_EQ(a.cost.has_value(), b.cost.has_value());
  if (a.cost) {
    EXPECT_EQ(a.cost->type, b.cost->type);
    EXPECT_EQ(a.cost->p, b.cost->p);
    expectSameVector(a.cost->centre, b.cost->centre, "cost centre");
    expectSameVector(a.cost->range, b.cost->range, "cost range");
    expectSameVector(a.cost->gain, b.cost->gain, "cost gain");
    EXPECT_EQ(a.cost->stepGain, b.cost->stepGain);
  }
  EXPECT_EQ(a.problem.tasks.size(), b.problem.tasks.size());
  EXPECT_EQ(a.problem.cost != nullptr, b.problem.cost != nullptr);
  EXPECT_EQ(a.problem.costGain, b.problem.costGain);
}

class ScenarioRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioRoundTrip, ShippedFileSurvivesToJsonAndBack) {
  const Scenario original = shipped(GetParam());
  const std::string text = toJson(original);
  const Scenario reread = parseScenario(text, "<round trip>");
  expectSameScenario(original, reread);
  EXPECT_EQ(toJson(reread), text);
  // The rebuilt problem runs to the same posture, bit for bit.
  TrajectoryPlan shortPlan = original.plan;
  shortPlan.intervals = 50;
  const TrajectoryResult a = runTrajectory(original.problem, shortPlan, original.obstacles);
  const TrajectoryResult b = runTrajectory(reread.problem, shortPlan, reread.obstacles);
  expectSameVector(a.finalPosture(), b.finalPosture(), "posture after 50 steps");
}

INSTANTIATE_TEST_SUITE_P(ScenarioShipped, ScenarioRoundTrip, ::testing::ValuesIn(kShipped),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

TEST(ScenarioRoundTripOf, EveryFeatureAtOnce) {
  // Values chosen to be awkward for a writer: one-sided limits, a pose task space, 0.1 (not
  // exact in binary), tiny and huge numbers, rk4, and every task and the cost.
  const char* text = R"({
    "version": 1, "name": "everything", "title": "All fields", "description": "Line one.\nTwo \"quoted\".",
    "arm": {"name": "custom", "joints": [
      {"type": "P", "length": 0, "limits": {"lower": -1e-300, "upper": null, "buffer": 0.1}},
      {"type": "R", "length": 0.7, "limits": {"upper": 1.5707963267948966, "buffer": 0}},
      {"type": "R", "length": 0.3},
      {"type": "R", "length": 0.2, "limits": {"lower": -2, "upper": 2, "buffer": 0.25}}]},
    "task_space": "pose",
    "initial_posture": [0.1, 0.2, 0.3, 0.4],
    "target": [0.9, 0.3, 0.5],
    "trajectory": {"period": 12.5, "intervals": 10, "deceleration": 2.5, "integrator": "rk4",
                   "reach_tolerance": 1e-6},
    "method": {"name": "config", "lambda": 0.3, "null_space_lambda": 0.05, "rank_tolerance": 1e-9,
               "main_weights": [3, 3, 1], "damping_weights": [0.1, 0, 0.2, 1e+12]},
    "tasks": [{"type": "orientation", "rate": -0.5, "weight": 2},
              {"type": "joint_positions", "rates": [0, 0.1, 0, 0], "weights": [0, 1, 0, 0]},
              {"type": "joint_positions"},
              {"type": "joint_limits", "w0": 75},
              {"type": "obstacles", "weight": 500, "critical_point": "line",
               "recovery_gain": 1.5}],
    "cost": {"type": "quadratic", "centre": [0, 0, 0, 0], "range": [1, 2, 3, 4], "step_gain": 0.5},
    "obstacles": [{"centre": [0.5, 0.5], "radius": 0.1, "velocity": [0.01, -0.02], "links": [3, 1]},
                  {"centre": [-0.5, 0.2], "radius": 0.05}]
  })";
  const Scenario original = parseScenario(text, "everything.json");
  const std::string written = toJson(original);
  const Scenario reread = parseScenario(written, "written.json");
  expectSameScenario(original, reread);
  EXPECT_EQ(toJson(reread), written);
  EXPECT_EQ(reread.obstacles[0].links, (std::vector<int>{2, 0}));  // 0-based in code
  EXPECT_NE(written.find("\"links\": [3, 1]"), std::string::npos) << written;
  EXPECT_NE(written.find("\"upper\": null"), std::string::npos);
  // The quoted description, the orientation target and the integrator survive.
  EXPECT_EQ(reread.description, "Line one.\nTwo \"quoted\".");
  EXPECT_EQ(reread.plan.integrator, Integrator::RungeKutta4);
  EXPECT_EQ(reread.problem.space, TaskSpace::PositionOrientation);
}

TEST(ScenarioRoundTripOf, ObstacleBodyRadiusIsWrittenOnlyWhenGiven) {
  Scenario scenario = shipped("example-2.9");
  ASSERT_EQ(scenario.obstacles.size(), 1u);
  // Without the field the body is derived from r_o, and stays derived through a save.
  EXPECT_FALSE(scenario.obstacles[0].bodyRadius.has_value());
  EXPECT_DOUBLE_EQ(scenario.obstacles[0].effectiveBodyRadius(), 0.13);
  const std::string derived = toJson(scenario);
  EXPECT_EQ(derived.find("body_radius"), std::string::npos) << derived;
  EXPECT_FALSE(parseScenario(derived, "derived").obstacles[0].bodyRadius.has_value());

  scenario.obstacles[0].bodyRadius = 0.1;  // not exact in binary
  const std::string given = toJson(scenario);
  EXPECT_NE(given.find("\"body_radius\": 0.1"), std::string::npos) << given;
  const Scenario reread = parseScenario(given, "given");
  ASSERT_TRUE(reread.obstacles[0].bodyRadius.has_value());
  EXPECT_EQ(*reread.obstacles[0].bodyRadius, 0.1);
  EXPECT_EQ(reread.obstacles[0], scenario.obstacles[0]);
  EXPECT_EQ(toJson(reread), given);
  EXPECT_TRUE(reread.warnings.empty());
  // Equal to the radius is allowed: a body that fills its surface of influence.
  scenario.obstacles[0].bodyRadius = scenario.obstacles[0].radius;
  EXPECT_EQ(parseScenario(toJson(scenario), "full").obstacles[0].bodyRadius, 0.15);
}

TEST(ScenarioRoundTripOf, UnchangedPresetIsWrittenByName) {
  const std::string written = toJson(shipped("example-2.6"));
  EXPECT_NE(written.find("\"arm\": \"PRR\""), std::string::npos) << written;
  Scenario edited = shipped("example-2.6");
  edited.problem.model.joints[1].length = 0.6;
  const std::string custom = toJson(edited);
  EXPECT_EQ(custom.find("\"arm\": \"PRR\""), std::string::npos);
  EXPECT_EQ(parseScenario(custom, "edited").problem.model.joints[1].length, 0.6);
}

TEST(ScenarioRoundTripOf, RebuildAfterEditingTheTaskData) {
  Scenario scenario = shipped("example-2.7");
  scenario.tasks[0].w0 = 80.0;
  rebuildScenarioProblem(scenario);
  const Scenario reread = parseScenario(toJson(scenario), "edited");
  EXPECT_EQ(reread.tasks[0].w0, 80.0);
  expectSameScenario(scenario, reread);
}

// -- accepted with a warning ------------------------------------------------------------------

// A complete, valid RRP document; the error cases below each break one thing in it.
const char* const kBase = R"({
  "version": 1,
  "name": "base",
  "title": "Base",
  "description": "Every section.",
  "arm": {"name": "RRP", "joints": [
    {"type": "R", "length": 1.0},
    {"type": "R", "length": 0.5},
    {"type": "P", "length": 0.5, "limits": {"lower": -0.3, "upper": 0.3, "buffer": 0.02}}]},
  "task_space": "position",
  "initial_posture": [0.1, 0.2, 0.0],
  "target": [1.5, 0.5],
  "trajectory": {"period": 10, "intervals": 100, "deceleration": 2, "integrator": "euler"},
  "method": {"name": "config", "lambda": 0.1, "main_weights": [1, 1], "damping_weights": [0.1, 0.1, 0.1]},
  "tasks": [{"type": "joint_limits", "w0": 50}, {"type": "obstacles", "weight": 1000, "critical_point": "clamp"}],
  "cost": {"type": "p_norm", "p": 6, "centre": [0, 0, 0], "range": [1, 1, 0.6], "gain": [0, 0, 1], "step_gain": 1},
  "obstacles": [{"centre": [1.2, 0.8], "radius": 0.1, "velocity": [0, 0], "links": [2, 3]}]
})";

std::string edited(const std::string& from, const std::string& to) {
  std::string text = kBase;
  const std::size_t at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "the base document has no \"" << from << "\"";
  else
    text.replace(at, from.size(), to);
  return text;
}

TEST(ScenarioWarnings, BaseDocumentLoadsAndRuns) {
  const Scenario scenario = parseScenario(kBase, "base.json");
  ASSERT_EQ(scenario.warnings.size(), 1u);
  EXPECT_EQ(scenario.warnings[0].rfind("cost:", 0), 0u) << scenario.warnings[0];
  EXPECT_EQ(scenario.problem.tasks.size(), 2u);
  EXPECT_FALSE(runTrajectory(scenario).failed);
}

TEST(ScenarioWarnings, NegativeBufferIsTakenAsItsMagnitude) {
  const Scenario scenario =
      parseScenario(edited("\"buffer\": 0.02", "\"buffer\": -0.02"), "b.json");
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[2].limits->buffer, 0.02);
  ASSERT_EQ(scenario.warnings.size(), 2u);
  EXPECT_EQ(scenario.warnings[0].rfind("arm.joints[2].limits.buffer: negative buffer", 0), 0u)
      << scenario.warnings[0];
}

TEST(ScenarioWarnings, ExplainWhatIsIgnored) {
  const auto warningsOf = [](const std::string& text) {
    return parseScenario(text, "w.json").warnings;
  };
  const auto mentions = [](const std::vector<std::string>& warnings, const std::string& what) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(mentions(warningsOf(edited("\"name\": \"config\"", "\"name\": \"dls\"")),
                       "does not use additional tasks"));
  EXPECT_TRUE(mentions(warningsOf(edited("[0.1, 0.2, 0.0]", "[0.1, 0.2, 0.5]")),
                       "starts outside its limits"));
  EXPECT_TRUE(
      mentions(warningsOf(edited("\"deceleration\": 2", "\"deceleration\": 0.5")), "alpha < 1"));
  EXPECT_TRUE(mentions(
      warningsOf(edited(
          ", {\"type\": \"obstacles\", \"weight\": 1000, \"critical_point\": \"clamp\"}", "")),
      "does not avoid them"));
}

// -- rejected -------------------------------------------------------------------------------

// A small valid document around a given "arm" value, for faults the base cannot express by a
// single substitution.
std::string withArm(const std::string& arm, const std::string& target = "[0.5, 0.5]") {
  return R"({"version": 1, "name": "small", "arm": )" + arm +
         R"(, "initial_posture": [0, 0, 0], "target": )" + target +
         R"(, "method": {"name": "dls"}})";
}

struct BadInput {
  const char* label;
  std::string text;
  const char* field;  // the path the error must name
};

std::vector<BadInput> badInputs() {
  return {
      // Missing required fields.
      {"missing version", edited("\"version\": 1,", ""), "version"},
      {"missing name", edited("\"name\": \"base\",", ""), "name"},
      {"missing posture", edited("\"initial_posture\": [0.1, 0.2, 0.0],", ""), "initial_posture"},
      {"missing arm", R"({"version": 1, "name": "a", "target": [1, 0], "method": {"name": "dls"}})",
       "arm"},
      {"misspelt arm", edited("\"arm\": {\"name\": \"RRP\",", "\"arms\": {\"name\": \"RRP\","),
       "arms"},
      {"missing length", edited("{\"type\": \"R\", \"length\": 1.0}", "{\"type\": \"R\"}"),
       "arm.joints[0].length"},
      {"missing joint type", edited("{\"type\": \"R\", \"length\": 0.5}", "{\"length\": 0.5}"),
       "arm.joints[1].type"},
      {"missing method name", edited("\"name\": \"config\", ", ""), "method.name"},
      {"missing target", edited("\"target\": [1.5, 0.5],", ""), "target"},
      {"missing cost range", edited("\"range\": [1, 1, 0.6], ", ""), "cost.range"},
      {"missing obstacle radius", edited("\"radius\": 0.1, ", ""), "obstacles[0].radius"},
      // Version.
      {"version too new", edited("\"version\": 1", "\"version\": 2"), "version"},
      {"version zero", edited("\"version\": 1", "\"version\": 0"), "version"},
      {"version fraction", edited("\"version\": 1", "\"version\": 1.5"), "version"},
      // Unknown fields.
      {"unknown top-level field", edited("\"title\"", "\"titel\""), "titel"},
      {"unknown trajectory field", edited("\"intervals\"", "\"interval\""), "trajectory.interval"},
      {"unknown limits field", edited("\"buffer\"", "\"tau\""), "arm.joints[2].limits.tau"},
      {"field of another task type",
       edited("{\"type\": \"obstacles\", \"weight\"", "{\"type\": \"obstacles\", \"w0\""),
       "tasks[1].w0"},
      {"p for the quadratic cost", edited("\"type\": \"p_norm\"", "\"type\": \"quadratic\""),
       "cost.p"},
      {"duplicate key", edited("\"period\": 10,", "\"period\": 10, \"period\": 20,"),
       "trajectory.period"},
      // Wrong types.
      {"document is an array", "[1, 2, 3]", ""},
      {"period is a string", edited("\"period\": 10", "\"period\": \"10\""), "trajectory.period"},
      {"arm is a number", withArm("5"), "arm"},
      {"joints is an object", withArm(R"({"joints": {"type": "R", "length": 1}})"), "arm.joints"},
      {"no joints", withArm(R"({"joints": []})"), "arm.joints"},
      {"posture entry is a string", edited("[0.1, 0.2, 0.0]", "[0.1, \"0.2\", 0.0]"),
       "initial_posture[1]"},
      {"name is a number", edited("\"name\": \"base\"", "\"name\": 7"), "name"},
      {"bad name characters", edited("\"name\": \"base\"", "\"name\": \"my scenario\""), "name"},
      // Vectors of the wrong length.
      {"short posture", edited("[0.1, 0.2, 0.0]", "[0.1, 0.2]"), "initial_posture"},
      {"long target", edited("[1.5, 0.5]", "[1.5, 0.5, 0]"), "target"},
      {"main weights too long", edited("\"main_weights\": [1, 1]", "\"main_weights\": [1, 1, 1]"),
       "method.main_weights"},
      {"damping weights short", edited("[0.1, 0.1, 0.1]", "[0.1, 0.1]"), "method.damping_weights"},
      {"cost centre long", edited("\"centre\": [0, 0, 0]", "\"centre\": [0, 0, 0, 0]"),
       "cost.centre"},
      {"obstacle centre 3-D", edited("\"centre\": [1.2, 0.8]", "\"centre\": [1.2, 0.8, 0]"),
       "obstacles[0].centre"},
      // Numbers out of range or not finite.
      {"overflowing number", edited("\"radius\": 0.1", "\"radius\": 1e999"), "obstacles[0].radius"},
      {"overflowing vector entry", edited("[1.5, 0.5]", "[1.5, -1e400]"), "target[1]"},
      {"magnitude above 1e12", edited("\"radius\": 0.1", "\"radius\": 1e13"),
       "obstacles[0].radius"},
      {"huge weight", edited("\"w0\": 50", "\"w0\": -1e300"), "tasks[0].w0"},
      {"period too short to divide by", edited("\"period\": 10", "\"period\": 1e-9"),
       "trajectory.period"},
      {"range too small to divide by",
       edited("\"range\": [1, 1, 0.6]", "\"range\": [1, 1e-300, 0.6]"), "cost.range[1]"},
      {"negative radius", edited("\"radius\": 0.1", "\"radius\": -0.1"), "obstacles[0].radius"},
      {"zero radius", edited("\"radius\": 0.1", "\"radius\": 0"), "obstacles[0].radius"},
      {"negative length", edited("\"length\": 0.5}", "\"length\": -0.5}"), "arm.joints[1].length"},
      {"lower above upper",
       edited("\"lower\": -0.3, \"upper\": 0.3", "\"lower\": 0.3, \"upper\": -0.3"),
       "arm.joints[2].limits.lower"},
      {"limits without sides", edited("\"lower\": -0.3, \"upper\": 0.3, ", ""),
       "arm.joints[2].limits"},
      {"zero intervals", edited("\"intervals\": 100", "\"intervals\": 0"), "trajectory.intervals"},
      {"negative intervals", edited("\"intervals\": 100", "\"intervals\": -5"),
       "trajectory.intervals"},
      {"too many intervals", edited("\"intervals\": 100", "\"intervals\": 100000000"),
       "trajectory.intervals"},
      {"huge intervals", edited("\"intervals\": 100", "\"intervals\": 1e300"),
       "trajectory.intervals"},
      {"fractional intervals", edited("\"intervals\": 100", "\"intervals\": 10.5"),
       "trajectory.intervals"},
      {"zero period", edited("\"period\": 10", "\"period\": 0"), "trajectory.period"},
      {"negative period", edited("\"period\": 10", "\"period\": -1"), "trajectory.period"},
      {"zero deceleration", edited("\"deceleration\": 2", "\"deceleration\": 0"),
       "trajectory.deceleration"},
      {"negative lambda", edited("\"lambda\": 0.1", "\"lambda\": -0.1"), "method.lambda"},
      {"zero main weight", edited("\"main_weights\": [1, 1]", "\"main_weights\": [1, 0]"),
       "method.main_weights[1]"},
      {"zero range", edited("\"range\": [1, 1, 0.6]", "\"range\": [1, 1, 0]"), "cost.range[2]"},
      {"negative gain", edited("\"gain\": [0, 0, 1]", "\"gain\": [0, -1, 1]"), "cost.gain[1]"},
      {"p below one", edited("\"p\": 6", "\"p\": 0.5"), "cost.p"},
      {"p too large", edited("\"p\": 6", "\"p\": 1000"), "cost.p"},
      {"zero w0", edited("\"w0\": 50", "\"w0\": 0"), "tasks[0].w0"},
      // Unknown names.
      {"unknown method", edited("\"name\": \"config\"", "\"name\": \"jacobian\""), "method.name"},
      {"unknown task", edited("\"type\": \"joint_limits\"", "\"type\": \"joint_limit\""),
       "tasks[0].type"},
      {"unknown cost", edited("\"type\": \"p_norm\"", "\"type\": \"infinity\""), "cost.type"},
      {"unknown integrator", edited("\"euler\"", "\"heun\""), "trajectory.integrator"},
      {"unknown critical point rule", edited("\"clamp\"", "\"segment\""),
       "tasks[1].critical_point"},
      {"unknown joint type",
       edited("{\"type\": \"R\", \"length\": 1.0}", "{\"type\": \"revolute\", \"length\": 1.0}"),
       "arm.joints[0].type"},
      {"unknown preset", withArm("\"RPR\""), "arm"},
      {"unknown task space", edited("\"position\"", "\"velocity\""), "task_space"},
      // Targets no posture reaches: 1 + 0.5 + max(|0.5 - 0.3|, |0.5 + 0.3|) = 2.3 m.
      {"target beyond reach", edited("[1.5, 0.5]", "[2.3, 0.1]"), "target"},
      {"target inside a revolute arm's hole",
       withArm(R"({"joints": [{"type": "R", "length": 1}, {"type": "R", "length": 0.5},
                             {"type": "R", "length": 0.2}]})",
               "[0.1, 0]"),  // |x| >= 2 * 1 - 1.7 = 0.3
       "target"},
      // Method and tasks that do not fit together; obstacles that do not fit the arm.
      {"augmented with 6 task rows", edited("\"name\": \"config\"", "\"name\": \"augmented\""),
       "tasks"},
      {"obstacles task without obstacles",
       edited(",\n  \"obstacles\": [{\"centre\": [1.2, 0.8], \"radius\": 0.1, \"velocity\": [0, "
              "0], \"links\": [2, 3]}]",
              ""),
       "tasks[1]"},
      {"link number too high", edited("\"links\": [2, 3]", "\"links\": [2, 4]"),
       "obstacles[0].links[1]"},
      {"link number zero (links are 1-based)", edited("\"links\": [2, 3]", "\"links\": [0, 3]"),
       "obstacles[0].links[0]"},
      {"link listed twice", edited("\"links\": [2, 3]", "\"links\": [2, 2]"),
       "obstacles[0].links[1]"},
      {"empty link list", edited("\"links\": [2, 3]", "\"links\": []"), "obstacles[0].links"},
      // The obstacle's body: a disc inside its surface of influence.
      {"zero body radius", edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": 0, "),
       "obstacles[0].body_radius"},
      {"negative body radius",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": -0.05, "),
       "obstacles[0].body_radius"},
      {"body larger than its surface of influence",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": 0.12, "),
       "obstacles[0].body_radius"},
      {"infinite body radius",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": 1e999, "),
       "obstacles[0].body_radius"},
      {"body radius as text",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": \"0.05\", "),
       "obstacles[0].body_radius"},
      // Compare mode has four ghost styles.
      {"five compare variants",
       edited("\"task_space\": \"position\",",
              "\"task_space\": \"position\", \"compare\": ["
              "{\"method\": {\"name\": \"dls\"}}, {\"method\": {\"name\": \"pinv\"}}, "
              "{\"method\": {\"name\": \"rowrank\"}}, {\"method\": {\"name\": \"config\"}}, "
              "{\"method\": {\"name\": \"nullspace\"}}],"),
       "compare"},
  };
}

TEST(ScenarioCompare, FourVariantsAreAcceptedInOrder) {
  const std::string text =
      edited("\"task_space\": \"position\",",
             "\"task_space\": \"position\", \"compare\": ["
             "{\"label\": \"a\", \"method\": {\"name\": \"dls\", \"lambda\": 0.2}}, "
             "{\"label\": \"b\", \"method\": {\"name\": \"pinv\"}}, "
             "{\"label\": \"c\", \"method\": {\"name\": \"rowrank\"}}, "
             "{\"label\": \"d\", \"method\": {\"name\": \"config\"}}],");
  const Scenario scenario = parseScenario(text, "four.json");
  ASSERT_EQ(scenario.variants.size(), 4u);
  EXPECT_EQ(scenario.variants[0].label, "a");
  EXPECT_EQ(scenario.variants[0].settings.method, Method::DampedLeastSquares);
  EXPECT_DOUBLE_EQ(scenario.variants[0].settings.lambda, 0.2);
  EXPECT_EQ(scenario.variants[3].label, "d");
  EXPECT_EQ(scenario.variants[3].settings.method, Method::ConfigurationControl);
}

TEST(ScenarioErrors, EveryBadInputNamesTheSourceAndTheField) {
  for (const BadInput& bad : badInputs()) {
    SCOPED_TRACE(bad.label);
    try {
      parseScenario(bad.text, "cases/bad.json");
      ADD_FAILURE() << "accepted";
    } catch (const ScenarioError& error) {
      const std::string message = error.what();
      EXPECT_EQ(error.field(), bad.field) << message;
      EXPECT_EQ(error.source(), "cases/bad.json");
      EXPECT_EQ(message.rfind("cases/bad.json", 0), 0u) << message;
      EXPECT_NE(message.find(bad.field), std::string::npos) << message;
      EXPECT_FALSE(error.problem().empty());
    }
  }
}

TEST(ScenarioErrors, AugmentedMethodAcceptsExactlyTheRedundantRows) {
  // n - m = 1 for the RRP arm in the plane: one orientation row fits.
  std::string text = edited(
      "[{\"type\": \"joint_limits\", \"w0\": 50}, {\"type\": \"obstacles\", \"weight\": 1000, "
      "\"critical_point\": \"clamp\"}]",
      "[{\"type\": \"orientation\", \"rate\": 0.1}]");
  const std::string config = "\"name\": \"config\"";
  text.replace(text.find(config), config.size(), "\"name\": \"augmented\"");
  const Scenario scenario = parseScenario(text, "augmented.json");
  EXPECT_EQ(scenario.problem.settings.method, Method::Augmented);
  EXPECT_EQ(scenario.problem.tasks.size(), 1u);
}

TEST(ScenarioErrors, SyntaxErrorGivesLineAndColumn) {
  const std::string text = "{\n  \"version\": 1,\n  \"name\": \"x\" \"title\": \"y\"\n}\n";
  try {
    parseScenario(text, "broken.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line(), 3);
    // The parser stops inside the unexpected "title" token (columns 15-21).
    EXPECT_GE(error.column(), 15);
    EXPECT_LE(error.column(), 21);
    EXPECT_EQ(std::string(error.what()).rfind("broken.json:3:", 0), 0u) << error.what();
    EXPECT_NE(std::string(error.what()).find("invalid JSON"), std::string::npos);
  }
}

TEST(ScenarioErrors, SyntaxErrorNamesTheFieldItIsIn) {
  try {
    parseScenario(edited("\"deceleration\": 2,", "\"deceleration\": 2,,"), "comma.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line(), 13);
    EXPECT_EQ(error.field(), "trajectory");
  }
  try {
    parseScenario("{\"version\": 1, \"target\": [1, 2e999]}", "inline.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line(), 1);
    EXPECT_EQ(error.field(), "target[1]");
    EXPECT_NE(error.problem().find("too large"), std::string::npos);
  }
}

TEST(ScenarioErrors, EmptyAndTruncatedInputs) {
  for (const std::string& text :
       {std::string(), std::string("   "), std::string(kBase).substr(0, 200)}) {
    try {
      parseScenario(text, "short.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ScenarioError& error) {
      EXPECT_GE(error.line(), 1) << error.what();
    }
  }
}

TEST(ScenarioErrors, UnknownFieldSuggestsTheClosestName) {
  try {
    parseScenario(edited("\"deceleration\"", "\"decceleration\""), "typo.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean \"deceleration\"?"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace redlab
