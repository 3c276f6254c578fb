#include "redlab/motion/trajectory_csv.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace redlab {
namespace {

// Enough digits to compare a row with the JSON report; CSV readers parse them all.
constexpr int kCsvDigits = 12;

std::vector<std::string> taskCoordinateNames(TaskSpace space) {
  std::vector<std::string> names{"x", "y"};
  if (space == TaskSpace::PositionOrientation)
    names.push_back("phi");
  return names;
}

// %.12g, what the stream with precision 12 wrote before, into the row's own buffer: a run of
// 10^6 rows writes each with one call instead of some twenty formatted stream insertions.
void appendNumber(std::string& row, double value) {
  row += ',';
  if (!std::isfinite(value))
    return;
  char text[32];
  const int length = std::snprintf(text, sizeof text, "%.*g", kCsvDigits, value);
  row.append(text, static_cast<std::size_t>(length));
}

template <typename Rows>
void appendColumn(std::string& row, const Rows& record, int k) {
  for (Eigen::Index i = 0; i < record.rows(); ++i)
    appendNumber(row, record(i, k));
}

std::string joined(const std::vector<std::string>& names, char separator) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : std::string(1, separator)) + names[i];
  return text;
}

// Appends name(i) for every bit i set in `bits` (i < count, at most 32), joined by '+'.
template <typename Name>
void appendSetBits(std::string& row, std::uint32_t bits, std::size_t count, Name name) {
  bool first = true;
  for (std::size_t i = 0; i < count && i < 32; ++i) {
    if ((bits & (1u << i)) == 0)
      continue;
    if (!first)
      row += '+';
    row += name(i);
    first = false;
  }
}

}  // namespace

std::vector<std::string> trajectoryCsvHeader(const ArmModel& arm, TaskSpace space,
                                             bool saturation) {
  std::vector<std::string> header{"t_s"};
  const auto jointUnit = [&arm](int i) {
    return arm.joints[static_cast<std::size_t>(i)].type == JointType::Prismatic ? "m" : "rad";
  };
  for (int i = 0; i < arm.dof(); ++i)
    header.push_back("q" + std::to_string(i + 1) + "_" + jointUnit(i));
  for (int i = 0; i < arm.dof(); ++i)
    header.push_back("qdot" + std::to_string(i + 1) + "_" + jointUnit(i) + "_s");
  const std::vector<std::string> coordinates = taskCoordinateNames(space);
  const auto taskUnit = [](const std::string& name) { return name == "phi" ? "rad" : "m"; };
  for (const std::string& name : coordinates)
    header.push_back(name + "_" + taskUnit(name));
  for (const std::string& name : coordinates)
    header.push_back(name + "dot_" + taskUnit(name) + "_s");
  for (const std::string& name : coordinates)
    header.push_back("planned_" + name + "dot_" + taskUnit(name) + "_s");
  header.push_back("path_deviation_m");
  header.push_back("active_tasks");
  if (saturation) {
    header.push_back("task_scale");
    header.push_back("saturated_joints");
  }
  return header;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const ArmModel& arm, TaskSpace space, std::ostream& out,
                                         bool saturation)
    : out_(out), saturation_(saturation) {
  out_ << joined(trajectoryCsvHeader(arm, space, saturation), ',') << '\n';
}

void TrajectoryCsvWriter::writeRow(const TrajectoryHistory& h, int k) {
  row_.clear();
  appendNumber(row_, h.time(k));
  row_.erase(0, 1);  // the first value has no comma before it
  appendColumn(row_, h.q(), k);
  appendColumn(row_, h.jointRates(), k);
  appendColumn(row_, h.x(), k);
  appendColumn(row_, h.achievedVelocity(), k);
  appendColumn(row_, h.plannedVelocity(), k);
  appendNumber(row_, h.pathDeviation(k));
  row_ += ',';
  appendSetBits(row_, h.activeTaskBits(k), h.taskNames.size(),
                [&h](std::size_t i) -> const std::string& { return h.taskNames[i]; });
  if (saturation_) {
    appendNumber(row_, h.taskScale(k));
    row_ += ',';
    // Joints numbered from 1, as the report's saturated_joints and the app's labels do.
    appendSetBits(row_, h.saturatedJointBits(k), static_cast<std::size_t>(h.dof()),
                  [](std::size_t i) { return std::to_string(i + 1); });
  }
  row_ += '\n';
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

std::uintmax_t projectedTrajectoryCsvBytes(const RedundancyProblem& problem, long long rows) {
  const ArmModel& arm = problem.model;
  const bool saturation = recordsSaturation(problem);
  TrajectoryHistory typical(arm.dof(), taskDimension(problem.space), 1, saturation);
  // A value whose %.12g takes the width of most of a run's numbers ("0.0123456789012").
  constexpr double kTypicalValue = 0.0123456789012;
  typical.setTime(0, kTypicalValue);
  typical.q().setConstant(kTypicalValue);
  typical.jointRates().setConstant(kTypicalValue);
  typical.x().setConstant(kTypicalValue);
  typical.achievedVelocity().setConstant(kTypicalValue);
  typical.plannedVelocity().setConstant(kTypicalValue);
  typical.setPathDeviation(0, kTypicalValue);
  for (const auto& task : problem.tasks)
    typical.taskNames.push_back(task->name());
  const auto allBits = [](std::size_t count) { return count >= 32 ? ~0u : (1u << count) - 1u; };
  typical.setActiveTaskBits(0, allBits(typical.taskNames.size()));
  // sns meets the task at most steps (s = 1) with no joint held at a bound.
  typical.setSaturation(0, 1.0, 0u);

  std::ostringstream text;
  TrajectoryCsvWriter writer(arm, problem.space, text, saturation);
  const auto header = static_cast<std::uintmax_t>(text.tellp());
  writer.writeRow(typical, 0);
  const auto row = static_cast<std::uintmax_t>(text.tellp()) - header;
  return header + row * static_cast<std::uintmax_t>(rows < 0 ? 0 : rows);
}

void writeTrajectoryCsv(const ArmModel& arm, TaskSpace space, const TrajectoryResult& result,
                        std::ostream& out) {
  TrajectoryCsvWriter writer(arm, space, out, result.history.recordsSaturation());
  for (int k = 0; k < result.history.steps(); ++k)
    writer.writeRow(result.history, k);
}

}  // namespace redlab
