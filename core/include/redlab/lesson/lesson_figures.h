#pragma once
/// \file
/// The numbers a lesson step's state shows, computed once in the core for every front end (the
/// app's lesson panel, `redundancy-cli lesson`): in trajectory mode q(t), x(t), x^d and
/// |x - x^d| of the scene's run with the step's method at the sample nearest the step's t; in
/// rates mode q-dot of the file's velocity section with the step's method; in live mode q and
/// x at the initial posture. They come from the run (runTrajectory(), Sec. 2.3) and the
/// velocity-level solve (resolveRates(), step 4) the app itself uses.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"

namespace redlab {

/// What a step shows in trajectory mode: the recorded instant nearest its t.
struct TrajectoryFigures {
  /// 0-based column of the run's history: k = round(t / dt), dt = T / N, clamped to the
  /// instants the run recorded (a run that failed early stops short).
  int sample{0};
  double time{0.0};     ///< t_k (s) of that instant
  Eigen::VectorXd q{};  ///< q(t_k) (rad or m per joint)
  Eigen::VectorXd x{};  ///< x(t_k) = f(q(t_k)) (m, m[, rad])
  /// x^d: the target of a line, x_d(t_k) of another path (the position, m).
  Eigen::Vector2d desired{Eigen::Vector2d::Zero()};
  /// |x - x^d| over the position components, in mm, the unit the app shows it in.
  double errorMillimetres{0.0};
  bool runFailed{false};  ///< The run stopped before t = T (its message says why).
  std::string runMessage{};
};

/// What a step shows in rates mode: q-dot of the velocity section.
struct RatesFigures {
  Eigen::VectorXd q{};           ///< The initial posture the rates are solved at.
  Eigen::VectorXd taskRate{};    ///< x-dot of the file
  Eigen::VectorXd jointRates{};  ///< q-dot (rad/s or m/s per joint)
  SolveStatus status{SolveStatus::Ok};
  std::string message{};  ///< Why the method failed, or empty.
};

/// What a step shows in live mode: the arm at its initial posture.
struct LiveFigures {
  Eigen::VectorXd q{};
  Eigen::VectorXd x{};
};

/// The figures of one step: exactly one of the three, for the step's mode.
struct LessonFigures {
  LessonMode mode{LessonMode::Trajectory};
  std::optional<TrajectoryFigures> trajectory{};
  std::optional<RatesFigures> rates{};
  std::optional<LiveFigures> live{};
};

/// q-dot of the file's velocity section at the initial posture with `settings`
/// (resolveInitialRates()). Throws std::invalid_argument for a scene without a velocity section.
RatesFigures velocityRates(const Scenario& scenario, const ResolverSettings& settings);

/// The figures of `step` on `scenario` (lessonMode(), lessonSettings() say what it shows). A
/// trajectory step runs the scene's plan with the step's method. Throws std::invalid_argument
/// when the scene cannot give them (a rates step without a velocity section).
LessonFigures lessonFigures(const Scenario& scenario, const LessonStep& step);

}  // namespace redlab
