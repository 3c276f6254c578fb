// Plans a shipped scenario with the installed core and checks the run, so that the headers,
// the static library and what it links (Box2D for the collision check, muparser for a typed
// Jacobian, the JSON parser compiled into it) are all exercised from outside the project.
//   consumer <scenario.json>   exit 0 when the run reaches its target without a collision
//                              and a Jacobian of zeros is read and judged wrong

#include <cstdio>
#include <exception>
#include <string>

#include "redlab/environment/collision_check.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/lesson/exercise_check.h"
#include "redlab/motion/run_report.h"
#include "redlab/scenario/scenario.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer <scenario.json>\n");
    return 2;
  }
  try {
    const redlab::Scenario scenario = redlab::loadScenarioFile(argv[1]);
    const redlab::TrajectoryResult run = redlab::runTrajectory(scenario);
    const redlab::RunCollisionSummary collisions =
        redlab::checkTrajectory(scenario.problem.model, run, scenario.obstacles);
    std::printf("%s: %d steps, residual %.3g m, %s\n", scenario.name.c_str(), run.recordedSteps,
                run.residual, collisions.collided() ? "collided" : "no collision");
    // J_e typed as zeros: muparser reads every entry, and the arm's J_e is not zero.
    redlab::LessonExercise exercise;
    exercise.answer = redlab::AnswerKind::Jacobian;
    std::string zeros;
    for (int r = 0; r < redlab::taskDimension(scenario.problem.space); ++r)
      for (int c = 0; c < scenario.problem.model.dof(); ++c)
        zeros += std::string(c ? ", " : (r ? "; " : "")) + "0*q1";
    const redlab::AnswerCheck check = redlab::checkAnswer(scenario, exercise, zeros);
    std::printf("a zero Jacobian: %s\n", check.message.c_str());
    const bool judged = check.inputProblem.empty() && !check.right;
    return run.reachedTarget && !run.failed && !collisions.collided() && judged ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "consumer: %s\n", error.what());
    return 1;
  }
}
