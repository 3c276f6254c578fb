// The two front ends agree on a run's figures: for every shipped scene and 20 seeded random
// scenes, `run --json` of the CLI and the app's session (its run report and the summary the
// status line words) give the same numbers. Both read one RunReport now; this checks what each
// front end hands out, not the report against itself.

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/run_summary.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/lab_session.h"
#include "sample_arms.h"
#include "shipped_scenarios.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

using nlohmann::json;

// JSON numbers are written with the shortest text that reads back as the same double.
void expectSameNumber(const json& value, double expected, const char* key) {
  SCOPED_TRACE(key);
  if (!std::isfinite(expected)) {
    EXPECT_TRUE(value.is_null()) << value;
    return;
  }
  ASSERT_TRUE(value.is_number()) << value;
  EXPECT_EQ(value.get<double>(), expected);
}

void expectSameVector(const json& value, const Eigen::VectorXd& expected) {
  ASSERT_EQ(value.size(), static_cast<std::size_t>(expected.size()));
  for (Eigen::Index i = 0; i < expected.size(); ++i)
    EXPECT_EQ(value[static_cast<std::size_t>(i)].get<double>(), expected[i]) << i;
}

const RunMessage* said(const LabSession& session, RunMessageId id) {
  for (const RunMessage& message : session.runSummary())
    if (message.id == id)
      return &message;
  return nullptr;
}

// The scene's figures as run --json prints them against those of the session's run.
void expectSameFigures(const json& cli, const LabSession& session) {
  ASSERT_TRUE(session.runReport().has_value());
  const RunReport& app = *session.runReport();
  EXPECT_EQ(cli["steps"].get<int>(), app.recordedSteps);
  EXPECT_EQ(cli["reached"].get<bool>(), app.reachedTarget);
  EXPECT_EQ(cli["failed"].get<bool>(), app.failed);
  expectSameNumber(cli["residual"], app.endError, "residual");
  expectSameNumber(cli["max_joint_rate"], app.maxJointRate, "max_joint_rate");
  EXPECT_EQ(cli["limit_violation_steps"].get<int>(), app.limitViolationSteps);
  EXPECT_EQ(cli["collisions"].get<int>(), app.contacts.collidingSteps);
  EXPECT_EQ(cli["touch_count"].get<int>(), app.contacts.touchCount);
  EXPECT_EQ(cli["soi_steps"].get<int>(), app.soiSteps);
  expectSameNumber(cli["min_clearance"], app.contacts.minClearance, "min_clearance");
  if (cli.contains("max_path_error"))
    expectSameNumber(cli["max_path_error"], app.maxPathError, "max_path_error");
  ASSERT_EQ(cli.contains("cycle_drift"), app.cycles > 0);
  if (app.cycles > 0) {
    const json& drift = cli["cycle_drift"];
    ASSERT_EQ(drift.size(), app.cycleDrift.size());
    for (std::size_t c = 0; c < drift.size(); ++c) {
      EXPECT_EQ(drift[c].get<double>(), app.cycleDrift[c]) << "cycle " << c + 1;
      expectSameVector(cli["cycle_postures"][c], app.cyclePostures[c]);
    }
  }
  ASSERT_EQ(cli.contains("min_task_scale"), app.saturation.has_value());
  if (app.saturation) {
    expectSameNumber(cli["min_task_scale"], app.saturation->minTaskScale, "min_task_scale");
    EXPECT_EQ(cli["scaled_steps"].get<int>(), app.saturation->scaledSteps);
  }
  for (const auto& [name, steps] : app.activeTaskSteps)
    EXPECT_EQ(cli["active_task_steps"][name].get<int>(), steps) << name;

  // The status line's numbers are the CLI's too.
  if (const RunMessage* drift = said(session, RunMessageId::CycleDrift)) {
    ASSERT_EQ(drift->args.size(), cli["cycle_drift"].size());
    for (std::size_t c = 0; c < drift->args.size(); ++c)
      EXPECT_EQ(drift->number(c), cli["cycle_drift"][c].get<double>());
  }
  if (const RunMessage* drift = said(session, RunMessageId::ClosedPathDrift)) {
    EXPECT_EQ(drift->number(0), cli["cycle_drift"].back().get<double>());
  }
  if (const RunMessage* reached = said(session, RunMessageId::ReachedTarget)) {
    EXPECT_EQ(reached->number(0), cli["residual"].get<double>());
  }
  if (const RunMessage* followed = said(session, RunMessageId::PathFollowed)) {
    EXPECT_EQ(followed->number(0), cli["max_path_error"].get<double>());
    EXPECT_EQ(followed->number(1), cli["residual"].get<double>());
  }
  if (const RunMessage* scale = said(session, RunMessageId::TaskScale)) {
    EXPECT_EQ(scale->number(0), cli["min_task_scale"].get<double>());
  }
}

// A compare file's ghosts against the CLI's variants: the compare table's row of each.
void expectSameRows(const json& runs, const LabSession& session) {
  const std::vector<ComparisonFigures> rows = session.comparison();
  ASSERT_EQ(rows.size(), runs.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].label);
    const json& run = runs[i];
    if (run.contains("refused")) {
      EXPECT_TRUE(rows[i].failed);
      continue;
    }
    expectSameNumber(run["residual"], rows[i].finalError, "residual");
    expectSameNumber(run["max_joint_rate"], rows[i].largestJointRate, "max_joint_rate");
    EXPECT_EQ(run["limit_violation_steps"].get<int>(), rows[i].limitViolations);
    EXPECT_EQ(run["collisions"].get<int>(), rows[i].collidingSteps);
    expectSameNumber(run["min_clearance"], rows[i].smallestClearance, "min_clearance");
    const bool drifts = run.contains("cycle_drift") && !run["cycle_drift"].empty();
    ASSERT_EQ(rows[i].cycleDrift.has_value(), drifts);
    if (drifts) {
      EXPECT_EQ(*rows[i].cycleDrift, run["cycle_drift"].back().get<double>());
    }
  }
}

// Returns 1 when the scene's run touched an obstacle's body (0 else), for the coverage count.
int expectFrontEndsAgree(const std::string& argument, const Scenario& scene) {
  const CliRun run = runCliArgs({"run", argument, "--json"});
  EXPECT_TRUE(run.exitCode == 0 || run.exitCode == 3) << run.err;
  if (run.out.empty())
    return 0;
  const json report = json::parse(run.out);

  LabSession session;
  EXPECT_TRUE(session.apply(edit::LoadScene{scene}).ok());
  const std::string refused = session.planTrajectory();
  EXPECT_TRUE(refused.empty()) << refused;
  const json& sceneReport = report.is_array() ? report[0] : report;
  expectSameFigures(sceneReport, session);
  if (report.is_array())
    expectSameRows(report, session);
  return sceneReport["collisions"].get<int>() > 0 ? 1 : 0;
}

TEST(RunReportAgreement, EveryShippedSceneGivesTheSameFiguresInTheCliAndTheApp) {
  for (const std::string& name : samples::kShippedScenarios) {
    SCOPED_TRACE(name);
    expectFrontEndsAgree(name, samples::shipped(name));
  }
}

// A random scene of seed `seed`: a random arm (revolute, or with prismatic joints, so that
// the drift adds metres and radians) from a random posture to a reachable target, along a
// line, an open or closed polyline or a circle, past a random obstacle; read back from its
// file as the CLI reads it. A path the reader refuses becomes a line.
Scenario randomScene(std::uint32_t seed) {
  std::mt19937 rng(seed);
  const int n = 3 + samples::uniformIndex(rng, 3);
  Scenario scene = samples::shipped("example-2.6");
  scene.name = "random-" + std::to_string(seed);
  scene.problem.model =
      seed % 2 == 0 ? samples::randomRevoluteArm(seed, n) : samples::randomArm(seed, n);
  const ArmModel& arm = scene.problem.model;
  const auto tip = [&arm](const Eigen::VectorXd& q) -> Eigen::Vector2d {
    return forwardKinematics(arm, q, TaskSpace::Position).head<2>();
  };
  scene.plan.initialPosture = samples::randomPosture(arm, rng);
  scene.plan.target = tip(samples::randomPosture(arm, rng));
  scene.plan.intervals = 400;
  scene.plan.period = 4.0;
  scene.problem.settings.method =
      seed % 3 == 0 ? Method::PseudoInverse : Method::DampedLeastSquares;
  // An obstacle on the way: at a link's middle of a posture between start and end.
  const Eigen::VectorXd between = samples::randomPosture(arm, rng);
  Obstacle obstacle;
  obstacle.centre = 0.5 * (tip(between) + tip(scene.plan.initialPosture));
  obstacle.radius = samples::uniform(rng, 0.05, 0.2);
  scene.obstacles = {obstacle};
  const Eigen::Vector2d start = tip(scene.plan.initialPosture);
  TrajectoryPath& path = scene.plan.path;
  switch (seed % 4) {
    case 1:
      path.type = PathType::Polyline;
      path.points = {tip(samples::randomPosture(arm, rng)), Eigen::Vector2d(scene.plan.target)};
      break;
    case 2:  // closed: back onto x_1, one cycle
      path.type = PathType::Polyline;
      path.points = {tip(samples::randomPosture(arm, rng)), tip(between), start};
      break;
    case 3:
      path.type = PathType::Circle;
      path.centre = 0.8 * start;
      path.cycles = 2;
      break;
    default:
      break;
  }
  try {
    return parseScenario(toJson(scene), scene.name);
  } catch (const std::exception&) {
    scene.plan.path = TrajectoryPath{};
    return parseScenario(toJson(scene), scene.name);
  }
}

TEST(RunReportAgreement, TwentySeededRandomScenesGiveTheSameFiguresInTheCliAndTheApp) {
  const TempDirectory directory;
  int closed = 0;
  int alongPaths = 0;
  int withContacts = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario scene = randomScene(seed);
    closed += scene.plan.path.type == PathType::Polyline &&
                      isClosedPath(scene.plan.path,
                                   forwardKinematics(scene.problem.model, scene.plan.initialPosture,
                                                     TaskSpace::Position)
                                       .head<2>())
                  ? 1
                  : 0;
    alongPaths += scene.plan.path.type != PathType::Line ? 1 : 0;
    const std::string file = directory.write(scene.name + ".json", toJson(scene));
    withContacts += expectFrontEndsAgree(file, scene);
  }
  // The seeds cover what the figures are about, not only lines far from the obstacle.
  EXPECT_GT(closed, 0) << "some random scene is a closed polyline";
  EXPECT_GE(alongPaths, 5);
  EXPECT_GT(withContacts, 0) << "some random scene touches its obstacle";
}

}  // namespace
}  // namespace redlab::cli::testing
