// The answer of an exercise computed from its scene, and a typed answer compared with it.

#include "redlab/lesson/exercise_check.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "lesson/answer_expressions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/text/number_format.h"
#include "redlab/text/number_parsing.h"

namespace redlab {
namespace {

using lesson_detail::ExpressionEvaluator;
using lesson_detail::ExpressionGrid;
using lesson_detail::splitExpressionGrid;

// Postures and link lengths at which a typed Jacobian is compared with the core's: enough that
// a wrong term cannot vanish at all of them by chance, seeded so that a remark names the same
// posture on every run.
constexpr int kExpressionSamples = 20;
constexpr unsigned kExpressionSeed = 20260214u;

const char* jointUnit(const Joint& joint) {
  return joint.type == JointType::Prismatic ? "m" : "rad";
}

std::string vectorText(const Eigen::VectorXd& v) {
  std::string text = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    text += (i ? ", " : "") + formatFixed(v[i]);
  return text + ")";
}

const Eigen::VectorXd& initialPosture(const Scenario& scenario) {
  return scenario.plan.initialPosture;
}

// The method of the lesson step that asks `exercise` (lessonSettings()): the step shows the
// scene with it and its figures are computed with it, so its answer is too. The file's own for
// an exercise that no step of the scene holds.
Scenario exerciseScene(const Scenario& scenario, const LessonExercise& exercise) {
  Scenario scene = scenario;
  if (scenario.lesson)
    for (const LessonStep& step : scenario.lesson->steps)
      if (step.exercise && step.exercise->id == exercise.id) {
        scene.problem.settings = lessonSettings(scenario, step.state);
        break;
      }
  return scene;
}

// The velocity section resolved as the app's rates mode, `rates` and the lesson's figures
// resolve it (resolveInitialRates(): the scene's method and tasks at its posture, the file's v).
InitialRates velocityStep(const Scenario& scenario, bool keepMatrices) {
  if (!scenario.velocity)
    throw std::invalid_argument("the scene has no \"velocity\" section to resolve joint rates of");
  ResolverSettings settings = scenario.problem.settings;
  settings.keepMatrices = keepMatrices;
  InitialRates rates = resolveInitialRates(scenario, settings);
  const Resolution& resolution = rates.step.resolution;
  if (!resolution.ok() || !resolution.jointRates.allFinite())
    throw std::invalid_argument("the scene's method gives no joint rates: " + resolution.message);
  return rates;
}

TrajectoryResult sceneRun(const Scenario& scenario) {
  if (scenario.velocity)
    throw std::invalid_argument("a velocity scene has no run to take q(T) or x(T) from");
  TrajectoryResult run = runTrajectory(scenario);
  if (run.failed || run.cancelled || run.size() == 0)
    throw std::invalid_argument("the scene's run did not finish: " + run.message);
  return run;
}

std::vector<std::string> taskLabels(TaskSpace space) {
  std::vector<std::string> labels{"x1", "x2"};
  if (taskDimension(space) == 3)
    labels.push_back("phi");
  return labels;
}

LabelledMatrix vectorEntry(const std::string& key, const std::string& name,
                           const Eigen::VectorXd& value, MatrixRole role) {
  LabelledMatrix entry;
  entry.key = key;
  entry.name = name;
  entry.latexName = name;
  entry.asciiName = name;
  entry.value = value;
  entry.shape = MatrixShape::Vector;
  entry.role = role;
  return entry;
}

// A number of the worked steps (n, m, r) as a one-entry vector with a remark.
LabelledMatrix numberEntry(const std::string& key, const std::string& name, double value,
                           const std::string& note) {
  LabelledMatrix entry =
      vectorEntry(key, name, Eigen::VectorXd::Constant(1, value), MatrixRole::Method);
  entry.note = note;
  return entry;
}

// --- Numbers -----------------------------------------------------------------------------

struct TypedNumbers {
  Eigen::VectorXd values{};  // In the answer's column-major order.
  std::string problem{};
};

TypedNumbers readTypedNumbers(std::string_view typed, const Eigen::MatrixXd& answer) {
  std::vector<std::string_view> rowTexts;
  for (std::size_t start = 0;;) {
    const std::size_t end = typed.find(';', start);
    rowTexts.push_back(typed.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos)
      break;
    start = end + 1;
  }
  std::vector<Eigen::VectorXd> rows;
  for (std::size_t r = 0; r < rowTexts.size(); ++r) {
    const NumberListReading reading = readNumberList(rowTexts[r]);
    if (!reading.ok())
      return {{},
              rowTexts.size() > 1 ? "row " + std::to_string(r + 1) + ": " + reading.problem
                                  : reading.problem};
    rows.push_back(reading.values);
  }
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (rows[r].size() != rows[0].size())
      return {{},
              "row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].size()) +
                  " numbers and row 1 " + std::to_string(rows[0].size())};
  const auto typedRows = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index typedColumns = rows[0].size();
  const Eigen::Index count = typedRows * typedColumns;
  const bool typedVector = typedRows == 1 || typedColumns == 1;
  if (count != answer.size() && (answer.cols() == 1 || typedVector))
    return {{}, std::to_string(answer.size()) + " numbers expected, got " + std::to_string(count)};
  if (answer.cols() > 1 && (typedRows != answer.rows() || typedColumns != answer.cols()))
    return {{},
            "a " + std::to_string(answer.rows()) + " x " + std::to_string(answer.cols()) +
                " matrix expected, got " + std::to_string(typedRows) + " x " +
                std::to_string(typedColumns)};
  Eigen::VectorXd values(count);
  // A vector reads in the order typed; a matrix in the answer's column-major order.
  for (Eigen::Index r = 0; r < typedRows; ++r)
    for (Eigen::Index c = 0; c < typedColumns; ++c)
      values[typedVector ? r * typedColumns + c : c * typedRows + r] =
          rows[static_cast<std::size_t>(r)][c];
  return {values, {}};
}

AnswerCheck checkNumbers(const ExerciseAnswer& answer, const TypedNumbers& typed) {
  AnswerCheck check;
  const Eigen::Map<const Eigen::VectorXd> expected(answer.value.data(), answer.value.size());
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    ComponentCheck component;
    component.index = static_cast<int>(i);
    component.label = answer.labels[static_cast<std::size_t>(i)];
    component.tolerance = answer.wholeNumber ? 0.0 : kAnswerTolerance;
    const double yours = typed.values[i];
    const std::string& unit = answer.units[static_cast<std::size_t>(i)];
    component.right = answer.wholeNumber ? yours == expected[i]
                                         : std::abs(yours - expected[i]) <= kAnswerTolerance;
    if (!component.right)
      component.remark =
          answer.wholeNumber
              ? component.label + ": yours " + formatNumber(yours) + " is not the answer"
              : component.label + ": yours " + formatNumber(yours) +
                    ", the answer differs by more than " + formatNumber(kAnswerTolerance) +
                    (unit.empty() ? "" : " " + unit);
    check.components.push_back(std::move(component));
  }
  return check;
}

// --- Expressions -------------------------------------------------------------------------

struct ExpressionSamples {
  std::vector<Eigen::VectorXd> postures;
  std::vector<Eigen::VectorXd> lengths;
  std::vector<Eigen::MatrixXd> jacobians;
};

// Revolute joints anywhere on the circle, slides within +-0.3 m, link lengths of 0.3 to 1.2 m:
// the range of the book's arms, where no entry of J_e is large enough for the relative
// tolerance to hide a wrong term.
ExpressionSamples sampleJacobians(const ArmModel& arm, TaskSpace space) {
  std::mt19937 generator(kExpressionSeed);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> slide(-0.3, 0.3);
  std::uniform_real_distribution<double> length(0.3, 1.2);
  ExpressionSamples samples;
  ArmModel model = arm;
  const int n = model.dof();
  for (int s = 0; s < kExpressionSamples; ++s) {
    Eigen::VectorXd q(n);
    Eigen::VectorXd l(n);
    for (int i = 0; i < n; ++i) {
      Joint& joint = model.joints[static_cast<std::size_t>(i)];
      q[i] = joint.type == JointType::Prismatic ? slide(generator) : angle(generator);
      l[i] = length(generator);
      joint.length = l[i];
    }
    samples.jacobians.push_back(endEffectorJacobian(model, q, space));
    samples.postures.push_back(q);
    samples.lengths.push_back(l);
  }
  return samples;
}

AnswerCheck checkJacobian(const Scenario& scenario, const ExerciseAnswer& answer,
                          std::string_view typed) {
  AnswerCheck check;
  const ExpressionGrid grid = splitExpressionGrid(typed);
  if (!grid.problem.empty()) {
    check.inputProblem = grid.problem;
    return check;
  }
  const auto m = answer.value.rows();
  const auto n = answer.value.cols();
  if (static_cast<Eigen::Index>(grid.rows.size()) != m) {
    check.inputProblem = std::to_string(m) + " rows expected (separated by ';'), got " +
                         std::to_string(grid.rows.size());
    return check;
  }
  ExpressionEvaluator evaluator(static_cast<int>(n));
  for (Eigen::Index r = 0; r < m; ++r) {
    const auto& row = grid.rows[static_cast<std::size_t>(r)];
    if (static_cast<Eigen::Index>(row.size()) != n) {
      check.inputProblem = "row " + std::to_string(r + 1) + ": " + std::to_string(n) +
                           " entries expected, got " + std::to_string(row.size());
      return check;
    }
  }
  // Added column-major, as the components are numbered.
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index r = 0; r < m; ++r) {
      const std::string problem =
          evaluator.add(grid.rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)],
                        static_cast<int>(r) + 1, static_cast<int>(c) + 1);
      if (!problem.empty()) {
        check.inputProblem = problem;
        return check;
      }
    }
  const ExpressionSamples samples = sampleJacobians(scenario.problem.model, scenario.problem.space);
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index r = 0; r < m; ++r) {
      const auto index = static_cast<std::size_t>(c * m + r);
      ComponentCheck component;
      component.index = static_cast<int>(index);
      component.label = answer.labels[index];
      component.right = true;
      for (std::size_t s = 0; s < samples.postures.size() && component.right; ++s) {
        const double yours = evaluator.evaluate(index, samples.postures[s], samples.lengths[s]);
        const double exact = samples.jacobians[s](r, c);
        // Relative beyond 1: an entry such as l1 + l2 + l3 is compared to its size.
        if (std::isfinite(yours) &&
            std::abs(yours - exact) <= kAnswerTolerance * std::max(1.0, std::abs(exact)))
          continue;
        component.right = false;
        component.remark = component.label + " at q = " + vectorText(samples.postures[s]) +
                           ", l = " + vectorText(samples.lengths[s]) + ": yours gives " +
                           (std::isfinite(yours) ? formatFixed(yours) : "no number") +
                           ", the Jacobian " + formatFixed(exact);
      }
      check.components.push_back(std::move(component));
    }
  return check;
}

std::string emptyAnswerProblem(const ExerciseAnswer& answer) {
  if (answer.kind == AnswerKind::Jacobian)
    return "the answer is empty (type J_e's rows separated by ';' and the entries of a row by "
           "',', e.g. -l1*sin(q1), ...; ...)";
  return "the answer is empty (type " + std::to_string(answer.value.size()) +
         (answer.value.size() == 1 ? " number" : " comma-separated numbers") + ")";
}

}  // namespace

ExerciseAnswer exerciseAnswer(const Scenario& file, const LessonExercise& exercise) {
  const Scenario scenario = exerciseScene(file, exercise);
  const ArmModel& arm = scenario.problem.model;
  const TaskSpace space = scenario.problem.space;
  ExerciseAnswer answer;
  answer.kind = exercise.answer;
  switch (exercise.answer) {
    case AnswerKind::DegreeOfRedundancy:
      answer.value = Eigen::MatrixXd::Constant(1, 1, degreeOfRedundancy(arm, space));
      answer.labels = {"r"};
      answer.units = {""};
      answer.wholeNumber = true;
      break;
    case AnswerKind::Jacobian: {
      answer.value = endEffectorJacobian(arm, initialPosture(scenario), space);
      for (Eigen::Index c = 0; c < answer.value.cols(); ++c)
        for (Eigen::Index r = 0; r < answer.value.rows(); ++r) {
          answer.labels.push_back("J[" + std::to_string(r + 1) + "," + std::to_string(c + 1) + "]");
          answer.units.emplace_back();
        }
      break;
    }
    case AnswerKind::JointRates:
      answer.value = velocityStep(scenario, false).step.resolution.jointRates;
      for (int i = 0; i < arm.dof(); ++i) {
        answer.labels.push_back("dq" + std::to_string(i + 1) + "/dt");
        answer.units.push_back(std::string(jointUnit(arm.joints[static_cast<std::size_t>(i)])) +
                               "/s");
      }
      break;
    case AnswerKind::FinalPosture:
      answer.value = sceneRun(scenario).finalPosture();
      for (int i = 0; i < arm.dof(); ++i) {
        answer.labels.push_back("q" + std::to_string(i + 1));
        answer.units.emplace_back(jointUnit(arm.joints[static_cast<std::size_t>(i)]));
      }
      break;
    case AnswerKind::FinalPosition: {
      answer.value = forwardKinematics(arm, sceneRun(scenario).finalPosture(), space);
      answer.labels = taskLabels(space);
      answer.units.assign(2, "m");
      if (taskDimension(space) == 3)
        answer.units.emplace_back("rad");
      break;
    }
  }
  return answer;
}

AnswerCheck checkAnswer(const Scenario& scenario, const LessonExercise& exercise,
                        std::string_view typed) {
  const ExerciseAnswer answer = exerciseAnswer(scenario, exercise);
  AnswerCheck check;
  if (typed.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    check.inputProblem = emptyAnswerProblem(answer);
  } else if (answer.kind == AnswerKind::Jacobian) {
    check = checkJacobian(scenario, answer, typed);
  } else {
    const TypedNumbers numbers = readTypedNumbers(typed, answer.value);
    if (numbers.problem.empty())
      check = checkNumbers(answer, numbers);
    else
      check.inputProblem = numbers.problem;
  }
  if (!check.inputProblem.empty()) {
    check.components.clear();
    check.right = false;
    check.message = check.inputProblem;
    return check;
  }
  check.right = true;
  for (const ComponentCheck& component : check.components)
    if (!component.right) {
      check.right = false;
      check.message += (check.message.empty() ? "" : "; ") + component.remark;
    }
  if (check.right)
    check.message = "right";
  return check;
}

std::vector<LabelledMatrix> workedSteps(const Scenario& file, const LessonExercise& exercise) {
  const Scenario scenario = exerciseScene(file, exercise);
  const ArmModel& arm = scenario.problem.model;
  const TaskSpace space = scenario.problem.space;
  std::vector<LabelledMatrix> steps;
  switch (exercise.answer) {
    case AnswerKind::DegreeOfRedundancy:
    case AnswerKind::Jacobian: {
      const Eigen::VectorXd& q = initialPosture(scenario);
      steps.push_back(vectorEntry("q", "q", q, MatrixRole::Given));
      LabelledMatrix jacobian;
      jacobian.key = "J_e";
      jacobian.name = "J_e";
      jacobian.latexName = "J_e";
      jacobian.asciiName = "J_e";
      jacobian.equation = "2.2";
      jacobian.value = endEffectorJacobian(arm, q, space);
      const int n = arm.dof();
      const int m = taskDimension(space);
      LabelledMatrix joints = numberEntry("n", "n", n, "joints, the columns of J_e");
      LabelledMatrix rows = numberEntry("m", "m", m, "task coordinates, the rows of J_e");
      LabelledMatrix redundancy =
          numberEntry("r", "r = n - m", degreeOfRedundancy(arm, space), "degree of redundancy");
      if (exercise.answer == AnswerKind::Jacobian) {
        steps.push_back(joints);
        steps.push_back(rows);
        steps.push_back(std::move(jacobian));
      } else {
        steps.push_back(std::move(jacobian));
        steps.push_back(joints);
        steps.push_back(rows);
        steps.push_back(redundancy);
      }
      break;
    }
    case AnswerKind::JointRates: {
      ResolverSettings settings = scenario.problem.settings;
      settings.keepMatrices = true;
      const InitialRates rates = velocityStep(scenario, true);
      const RateStep& step = rates.step;
      steps = methodMatrices(settings, step.resolution, step.jacobian, step.extra,
                             StepInputs{initialPosture(scenario), rates.taskRate, step.secondary});
      if (steps.empty() || steps.back().key != "qdot")
        steps.push_back(vectorEntry("qdot", "dq/dt", step.resolution.jointRates, MatrixRole::Rate));
      break;
    }
    case AnswerKind::FinalPosture:
    case AnswerKind::FinalPosition: {
      const TrajectoryResult run = sceneRun(scenario);
      RedundancyProblem problem = scenario.problem;
      problem.settings.keepMatrices = true;
      // The last step of the run (column N - 1; the instant T has no step), solved again as the
      // run solved it.
      const int last = run.size() - 2;
      if (last >= 0) {
        VelocityResolver resolver(problem.settings);
        beginRecordedStep(resolver, problem.model, run.history, last);
        const Eigen::VectorXd q = run.history.q().col(last);
        const Eigen::VectorXd xdot = run.history.plannedVelocity().col(last);
        RateStep step;
        resolveRates(problem, scenario.obstacles, resolver, q, xdot, step);
        steps = methodMatrices(problem.settings, step.resolution, step.jacobian, step.extra,
                               StepInputs{q, xdot, step.secondary});
      }
      const Eigen::VectorXd qT = run.finalPosture();
      steps.push_back(vectorEntry("final_posture", "q(T)", qT, MatrixRole::Rate));
      if (exercise.answer == AnswerKind::FinalPosition)
        steps.push_back(vectorEntry("final_position", "x(T) = f(q(T))",
                                    forwardKinematics(arm, qT, space), MatrixRole::Rate));
      break;
    }
  }
  return steps;
}

}  // namespace redlab
