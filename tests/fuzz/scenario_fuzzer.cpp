// libFuzzer target for the scenario reader. parseScenario() must turn every input into either
// a Scenario or a ScenarioError; any other exception, a crash, a hang or undefined behaviour
// (the build adds ASan and UBSan) is a bug in the reader.
//
// An accepted scenario must also be usable: its plan passes checkPlan(), its settings are
// accepted by the resolver, toJson() reads back to the same document, and the first step of
// the position-level run (every task, the cost and the method evaluated at q_1) goes through
// without an exception. Later steps are not run: whether an integration with absurd but
// finite gains diverges is a property of the numbers, not of the reader.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "redlab/methods/velocity_resolver.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"

namespace {

void checkUsable(const redlab::Scenario& scenario) {
  redlab::checkPlan(scenario.problem, scenario.plan);
  redlab::VelocityResolver resolver(scenario.problem.settings);

  const std::string written = redlab::toJson(scenario);
  const redlab::Scenario reread = redlab::parseScenario(written, "<round trip>");
  if (redlab::toJson(reread) != written)
    std::abort();  // the writer and the reader disagree

  redlab::TrajectoryPlan shortPlan = scenario.plan;
  shortPlan.intervals = 1;
  // A circle's N must be a multiple of its cycles: one interval of one cycle of the same path.
  shortPlan.path.cycles = 1;
  // One interval admits alpha <= 1 only (checkPlan(): a larger alpha diverges).
  shortPlan.deceleration = std::min(shortPlan.deceleration, 1.0);
  redlab::runTrajectory(scenario.problem, shortPlan, scenario.obstacles);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  redlab::Scenario scenario;
  try {
    scenario = redlab::parseScenario(text, "<fuzz>");
  } catch (const redlab::ScenarioError&) {
    return 0;  // a rejected input is the expected outcome for almost every mutation
  }
  checkUsable(scenario);
  return 0;
}
