// A circle's N from --steps that its K does not divide: refused with exit 2, naming the flag
// and the multiples of K on either side, in the words the file reader uses.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"

namespace redlab::cli::testing {
namespace {

TEST(RunCycles, StepsThatKDoesNotDivideNameTheNearestMultiples) {
  const Scenario scene = loadScenarioFile(findScenario("cyclic-repeatability"));
  const int cycles = scene.plan.path.cycles;
  ASSERT_GT(cycles, 1);
  const int steps = 200 * cycles + 1;
  const CliRun run = runCliArgs({"run", "cyclic-repeatability", "--steps", std::to_string(steps)});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("--steps: " + cyclesMultipleProblem(steps, cycles)), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find(std::to_string(200 * cycles) + " or " + std::to_string(201 * cycles)),
            std::string::npos)
      << run.err;
  // A multiple runs.
  EXPECT_EQ(
      runCliArgs({"run", "cyclic-repeatability", "--steps", std::to_string(steps - 1)}).exitCode,
      0);
}

}  // namespace
}  // namespace redlab::cli::testing
