#pragma once
/// \file
/// Exercises that check a student's answer. The answer is computed from the scene by the core
/// (a run, a velocity-level solve, the Jacobian of the arm model), never stored in the file.
/// Numbers are typed in the app's number syntax (text/number_parsing.h): vectors "a, b, c",
/// matrix rows separated by ';'. Expressions in q1..qn and l1..ln (the Jacobian of Problem
/// 2.1) are evaluated with muparser and compared with the core's Jacobian at random postures
/// and link lengths, so that two equal forms are both right.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/labelled_matrix.h"

namespace redlab {

/// |yours - answer| at most this, in the component's unit, is right; whole numbers are exact.
inline constexpr double kAnswerTolerance = 1e-3;

/// The answer of an exercise on its scene.
struct ExerciseAnswer {
  AnswerKind kind{AnswerKind::JointRates};
  /// The numbers: a column for a vector or a scalar; J_e at the scene's initial posture for
  /// a Jacobian (whose check compares expressions, not these numbers).
  Eigen::MatrixXd value{};
  /// One per component in column-major order: "dq1/dt", "q2", "J[1,3]", "r".
  std::vector<std::string> labels{};
  std::vector<std::string> units{};  ///< One per component: "m/s", "rad", "" (none).
  bool wholeNumber{false};           ///< Compared exactly (the degree of redundancy).
};

/// Computes the answer of `exercise` on `scenario` with the method of the lesson step that asks
/// it (lessonSettings(): the step's own or the file's), as that step shows the scene. Throws
/// std::invalid_argument when the scene cannot give it (a rates question on a scene without a
/// velocity section, a run that fails).
ExerciseAnswer exerciseAnswer(const Scenario& scenario, const LessonExercise& exercise);

/// How one component of a typed answer compares.
struct ComponentCheck {
  int index{0};         ///< 0-based, column-major, as ExerciseAnswer::labels.
  std::string label{};  ///< "dq2/dt", "J[2,3]"
  bool right{false};
  double tolerance{kAnswerTolerance};  ///< 0 for a whole number.
  /// Why it is wrong, naming the entry: "dq2/dt: yours 0.0419, the answer differs by more than
  /// 1e-3 rad/s"; for an expression the posture where it differs ("J[2,3] at q = (...), l =
  /// (...): yours gives 0.41, the Jacobian 0.97"). Empty when right.
  std::string remark{};
};

/// The outcome of checking a typed answer.
struct AnswerCheck {
  /// Non-empty when the text could not be read: "3 numbers expected, got 2", "unknown
  /// variable q4", "row 2: ...". Then `right` is false and `components` is empty.
  std::string inputProblem{};
  bool right{false};
  std::vector<ComponentCheck> components{};
  std::string message{};  ///< One line for the user: "right", or what is wrong and where.
};

/// Checks `typed` against the answer of `exercise` on `scenario`.
AnswerCheck checkAnswer(const Scenario& scenario, const LessonExercise& exercise,
                        std::string_view typed);

/// The worked steps: the method's labelled matrices at the scene's posture, with numbers and
/// equation numbers (the list methodMatrices() gives the Matrices tab and `rates --verbose`),
/// ending in the answer. For a run, those of the last step and then q(T); for the degree of
/// redundancy and the Jacobian, J_e with n, m and r.
std::vector<LabelledMatrix> workedSteps(const Scenario& scenario, const LessonExercise& exercise);

/// An exercise of a shipped scenario, found by id.
struct ExerciseEntry {
  std::string id{};
  std::string scenarioName{};  ///< "problem-2.2a"
  std::string scenarioPath{};
  int step{0};  ///< 0-based index of its lesson step.
};

/// Every exercise of the scenarios in the search path (listScenarioFiles()), sorted by id.
/// Files that do not load are skipped.
std::vector<ExerciseEntry> listExercises();

/// The exercise with `id`, or nullopt.
std::optional<ExerciseEntry> findExercise(const std::string& id);

}  // namespace redlab
