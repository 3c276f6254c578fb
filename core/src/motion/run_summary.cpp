#include "redlab/motion/run_summary.h"

#include <utility>

#include "redlab/motion/trajectory_path.h"

namespace redlab {

long long RunMessage::count(std::size_t i) const {
  if (i >= args.size())
    return 0;
  const long long* value = std::get_if<long long>(&args[i]);
  return value ? *value : 0;
}

double RunMessage::number(std::size_t i) const {
  if (i >= args.size())
    return 0.0;
  if (const double* value = std::get_if<double>(&args[i]))
    return *value;
  return static_cast<double>(count(i));
}

std::string RunMessage::text(std::size_t i) const {
  if (i >= args.size())
    return {};
  const std::string* value = std::get_if<std::string>(&args[i]);
  return value ? *value : std::string();
}

RunSummary summarizeRun(const RunReport& report, const TrajectoryPlan& plan) {
  RunSummary summary;
  std::vector<RunMessage>& said = summary.messages;
  const bool line = plan.path.type == PathType::Line;
  const long long steps = report.recordedSteps - 1;
  if (line)
    said.push_back(
        {RunMessageId::LinePlan,
         {steps, plan.period, static_cast<long long>(plan.intervals), plan.deceleration}});
  else
    said.push_back({RunMessageId::PathPlan,
                    {steps, plan.period, static_cast<long long>(plan.intervals),
                     std::string(pathTypeKey(plan.path.type)), plan.pathGain}});
  if (report.failed) {
    said.push_back({RunMessageId::MethodFailed, {report.message}});
  } else if (!line && report.recordedSteps > 0) {
    // A path is followed with a lag of about |x-dot_d| / K_p: the end is not the lesson, the
    // largest distance from x_d(t) is.
    said.push_back({RunMessageId::PathFollowed, {report.maxPathError, report.endError}});
  } else {
    said.push_back({report.reachedTarget ? RunMessageId::ReachedTarget : RunMessageId::MissedTarget,
                    {report.endError}});
  }
  const bool complete = !report.failed && !report.cancelled;
  if (complete && report.closedPath && !report.cycleDrift.empty()) {
    // A closed polyline is one cycle: the same question as a circle's.
    said.push_back({RunMessageId::ClosedPathDrift, {report.cycleDrift.back()}});
  }
  if (report.saturation) {
    // sns: a scale below 1 slowed the task to keep the joint rates in their box.
    said.push_back({RunMessageId::TaskScale,
                    {report.saturation->minTaskScale,
                     static_cast<long long>(report.saturation->scaledSteps)}});
  }
  if (complete && plan.path.type == PathType::Circle && !report.cycleDrift.empty()) {
    // The lesson of a closed path: does q come back after each cycle?
    RunMessage drift{RunMessageId::CycleDrift, {}};
    for (double value : report.cycleDrift)
      drift.args.emplace_back(value);
    said.push_back(std::move(drift));
  }
  summary.isError = report.failed || (line && !report.reachedTarget);
  return summary;
}

}  // namespace redlab
