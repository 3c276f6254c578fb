#pragma once
// Scenes for the exercise-check tests, built in code from version-1 documents so that they do
// not depend on the shipped files: the RRP arm of Problem 2.1 at a posture, with a velocity
// section and a method.

#include <string>

#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"

namespace redlab::lesson_test {

/// The RRP preset at `posture` ("[a, b, c]"), resolving x-dot = (0.5, 0) with `method` (a JSON
/// object) and `tasks` (a JSON list, may be "[]").
inline Scenario rrpVelocityScene(const std::string& posture,
                                 const std::string& method = R"({"name": "pinv"})",
                                 const std::string& tasks = "[]") {
  return parseScenario(R"({"version": 1, "name": "rrp-test", "title": "t", "description": "d",
    "arm": "RRP", "task_space": "position", "initial_posture": )" +
                           posture + R"(, "target": [1, 1],
    "velocity": {"task_rate": [0.5, 0]}, "method": )" +
                           method + R"(, "tasks": )" + tasks + "}",
                       "<rrp-test>");
}

/// Problem 2.2 (a)'s posture q = (pi/12, pi/3, 0.25 m).
inline const char* kProblem22aPosture = "[0.2617993877991494, 1.0471975511965976, 0.25]";

/// An exercise asking for `kind`.
inline LessonExercise exerciseOf(AnswerKind kind, const std::string& id = "test-exercise") {
  LessonExercise exercise;
  exercise.id = id;
  exercise.question.english = "?";
  exercise.answer = kind;
  return exercise;
}

}  // namespace redlab::lesson_test
