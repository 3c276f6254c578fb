// The figures of a lesson step: the scene's own run or velocity-level solve with the step's
// method, read at the step's instant. Nothing here recomputes what motion/ and methods/ give.

#include "redlab/lesson/lesson_figures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_path.h"

namespace redlab {
namespace {

TrajectoryFigures trajectoryFigures(const Scenario& scenario, const LessonState& state) {
  RedundancyProblem problem = scenario.problem;
  problem.settings = lessonSettings(scenario, state);
  const TrajectoryPlan& plan = scenario.plan;
  const TrajectoryResult run = runTrajectory(problem, plan, scenario.obstacles);
  if (run.size() == 0)
    throw std::invalid_argument("the run recorded no instant: " + run.message);
  TrajectoryFigures figures;
  // The recorded instant nearest t: t_k = k dt from t_1 = 0 (0-based column k).
  const double dt = plan.period / plan.intervals;
  const double t = state.time.value_or(0.0);
  const long long nearest = std::llround(t / dt);
  figures.sample = static_cast<int>(std::clamp<long long>(nearest, 0, run.size() - 1));
  figures.time = run.history.time(figures.sample);
  figures.q = run.history.q().col(figures.sample);
  figures.x = run.history.x().col(figures.sample);
  // Along a path the error that matters is the distance from x_d(t), not from its end, as
  // the app's status line measures it.
  if (plan.path.type == PathType::Line) {
    figures.desired = plan.target.head<2>();
  } else {
    const Eigen::Vector2d start = run.history.x().col(0).head<2>();
    figures.desired = PathReference(plan.path, start, plan.period).position(figures.time);
  }
  figures.errorMillimetres = 1e3 * (figures.desired - figures.x.head<2>()).norm();
  figures.runFailed = run.failed;
  figures.runMessage = run.message;
  return figures;
}

}  // namespace

RatesFigures velocityRates(const Scenario& scenario, const ResolverSettings& settings) {
  if (!scenario.velocity)
    throw std::invalid_argument("scenario \"" + scenario.name +
                                "\" has no \"velocity\" section to resolve");
  const InitialRates rates = resolveInitialRates(scenario, settings);
  RatesFigures figures;
  figures.q = scenario.plan.initialPosture;
  figures.taskRate = rates.taskRate;
  figures.jointRates = rates.step.resolution.jointRates;
  figures.status = rates.step.resolution.status;
  figures.message = rates.step.resolution.message;
  return figures;
}

LessonFigures lessonFigures(const Scenario& scenario, const LessonStep& step) {
  LessonFigures figures;
  figures.mode = lessonMode(scenario, step.state);
  switch (figures.mode) {
    case LessonMode::Trajectory:
      figures.trajectory = trajectoryFigures(scenario, step.state);
      break;
    case LessonMode::Rates:
      figures.rates = velocityRates(scenario, lessonSettings(scenario, step.state));
      break;
    case LessonMode::Live: {
      LiveFigures live;
      live.q = scenario.plan.initialPosture;
      live.x = forwardKinematics(scenario.problem.model, live.q, scenario.problem.space);
      figures.live = std::move(live);
      break;
    }
  }
  return figures;
}

}  // namespace redlab
