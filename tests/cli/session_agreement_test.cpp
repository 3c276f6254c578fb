// The app's trajectory mode and `redundancy-cli run` give the same run of a scene: after the
// live sandbox has been played with, the session still plans from the file's initial posture,
// and its end at t = T is the one the CLI prints (through runCli(), as a user would run it).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/lab_session.h"

namespace redlab::cli::testing {
namespace {

TEST(SessionAgreement, Example26AfterThreeSecondsLiveMatchesTheCliRunAtTheEnd) {
  const CliRun cli = runCliArgs({"run", "example-2.6", "--json"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const nlohmann::json report = nlohmann::json::parse(cli.out);

  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{loadScenarioFile(findScenario("example-2.6"))}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  ASSERT_TRUE(session.apply(edit::SetJointValue{0, 0.5}).ok());  // drops the opened run
  const double dt = session.liveOptions().timeStep;
  const int frames = static_cast<int>(std::lround(3.0 / dt));
  for (int k = 0; k < frames; ++k) {
    const double angle = 2.0 * k * dt;
    ASSERT_TRUE(session
                    .apply(edit::MoveTarget{
                        Eigen::Vector2d(0.9 + 0.3 * std::cos(angle), 0.9 + 0.3 * std::sin(angle))})
                    .ok());
    session.step();
  }
  ASSERT_TRUE(session.setMode(RunMode::Trajectory).empty()) << session.status();
  ASSERT_TRUE(session.trajectory().has_value());
  const TrajectoryResult& run = *session.trajectory();
  EXPECT_NEAR(run.history.time(run.size() - 1), 10.0, 1e-12);
  const nlohmann::json& q = report.at("q_final");
  ASSERT_EQ(static_cast<int>(q.size()), run.finalPosture().size());
  for (int i = 0; i < run.finalPosture().size(); ++i)
    EXPECT_NEAR(run.finalPosture()[i], q[i].get<double>(), 1e-12) << "q" << i + 1;
  const nlohmann::json& x = report.at("x_final");
  for (int i = 0; i < run.finalTaskPosition().size(); ++i)
    EXPECT_NEAR(run.finalTaskPosition()[i], x[i].get<double>(), 1e-12) << "x" << i + 1;
}

}  // namespace
}  // namespace redlab::cli::testing
