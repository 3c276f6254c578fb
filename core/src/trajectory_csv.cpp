#include "redlab/trajectory_csv.h"

#include <cmath>
#include <iomanip>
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

void writeNumber(std::ostream& out, double value) {
  out << ',';
  if (std::isfinite(value))
    out << value;
}

void writeColumn(std::ostream& out, const Eigen::MatrixXd& history, int k) {
  for (Eigen::Index i = 0; i < history.rows(); ++i)
    writeNumber(out, history(i, k));
}

std::string joined(const std::vector<std::string>& names, char separator) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : std::string(1, separator)) + names[i];
  return text;
}

}  // namespace

std::vector<std::string> trajectoryCsvHeader(const ArmModel& arm, TaskSpace space) {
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
  return header;
}

void writeTrajectoryCsv(const ArmModel& arm, TaskSpace space, const TrajectoryResult& result,
                        std::ostream& out) {
  out << joined(trajectoryCsvHeader(arm, space), ',') << '\n';

  const TrajectoryHistory& h = result.history;
  std::ostringstream rows;  // its own precision, so the caller's stream keeps its format
  rows << std::setprecision(kCsvDigits);
  for (int k = 0; k < h.steps(); ++k) {
    if (std::isfinite(h.time[k]))
      rows << h.time[k];
    writeColumn(rows, h.q, k);
    writeColumn(rows, h.jointRates, k);
    writeColumn(rows, h.x, k);
    writeColumn(rows, h.achievedVelocity, k);
    writeColumn(rows, h.plannedVelocity, k);
    writeNumber(rows, h.pathDeviation[k]);
    rows << ',' << joined(h.activeTaskNames(k), '+') << '\n';
  }
  out << rows.str();
}

}  // namespace redlab
