#pragma once
/// \file
/// A run's summary as structured messages, an id and its arguments, never as finished
/// sentences: the core says what is to be said (the run_report.h figures that matter for this
/// run), and each front end words it, the CLI in English, the app through Qt's tr(), so that a
/// second language reaches the status line without touching the core.

#include <string>
#include <variant>
#include <vector>

#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"

namespace redlab {

/// One statement of a run summary; its arguments, in order, are listed with each id. Lengths
/// are in m, times in s, joint quantities in each joint's own unit (rad or m).
enum class RunMessageId {
  /// The plan along a line: recorded steps - 1 (integer), T, N (integer), alpha.
  LinePlan,
  /// The plan along another path: recorded steps - 1 (integer), T, N (integer), the path's
  /// scenario key (text: "polyline", "circle"), K_p (1/s).
  PathPlan,
  /// The method failed and the run stopped: the method's message (text).
  MethodFailed,
  /// A path was followed: the largest path error, then the end error |x_{N+1} - x_d(T)|.
  PathFollowed,
  /// A line reached its target: the residual |x_{N+1} - x^d|.
  ReachedTarget,
  /// A line did not reach its target: the residual.
  MissedTarget,
  /// A closed polyline, one cycle: the drift |q(T) - q_1| (jointDrift()).
  ClosedPathDrift,
  /// sns slowed the task: the smallest task scale s, the slowed steps (integer).
  TaskScale,
  /// A circle: the drift |q - q_1| at the end of each cycle, one number per cycle.
  CycleDrift,
};

/// An argument of a message: a count, a number or a text.
using RunMessageArg = std::variant<long long, double, std::string>;

/// One statement: what is said (id) and its values (args, as RunMessageId lists them).
struct RunMessage {
  RunMessageId id{RunMessageId::LinePlan};
  std::vector<RunMessageArg> args{};

  /// Argument i as a count; 0 when it is not one.
  long long count(std::size_t i) const;
  /// Argument i as a number (a count converted); 0 when it is text or missing.
  double number(std::size_t i) const;
  /// Argument i as text; empty when it is not text.
  std::string text(std::size_t i) const;
};

/// Same id and the same arguments.
inline bool operator==(const RunMessage& a, const RunMessage& b) {
  return a.id == b.id && a.args == b.args;
}
inline bool operator!=(const RunMessage& a, const RunMessage& b) {
  return !(a == b);
}

/// A run's summary: the plan first, then its verdict, then what the run adds (drift, the task
/// scale), and whether it is bad news (the method failed, or a line missed its target).
struct RunSummary {
  std::vector<RunMessage> messages{};
  bool isError{false};
};

/// The summary of a run planned with `plan` whose figures are `report`.
RunSummary summarizeRun(const RunReport& report, const TrajectoryPlan& plan);

}  // namespace redlab
