#pragma once
/// \file
/// A recorded trajectory as CSV, one row per step k = 1 ... N + 1 after a header line. The CLI's
/// `run --csv` and the desktop app's File > Export trajectory write it, so both give the same
/// columns.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory.h"

namespace redlab {

/// The column names, units in their suffix: t_s, q<i>_rad|m, qdot<i>_rad_s|m_s, x_m, y_m
/// [, phi_rad], xdot_m_s, ydot_m_s [, phidot_rad_s] (achieved, J_e q-dot),
/// planned_xdot_m_s, planned_ydot_m_s [, planned_phidot_rad_s] (Eq. 2.69, or along a path
/// x-dot_d + K_p (x_d - x)), path_deviation_m (from the segment x_1 -> x^d, or along a path
/// |x_k - x_d(t_k)|), active_tasks. With `saturation` (a run of sns, recordsSaturation()) two
/// more follow: task_scale (s of the step, J q-dot = s x-dot; 1 when the task was met) and
/// saturated_joints. Other runs leave them out, so that their CSV keeps its columns.
std::vector<std::string> trajectoryCsvHeader(const ArmModel& arm, TaskSpace space,
                                             bool saturation = false);

/// Writes rows as a run produces them, so that `run --csv` keeps no copy of the trajectory:
/// the header on construction, then one row per writeRow(). active_tasks joins the names of
/// the tasks with an active row by '+' and is empty when none is. The last row has no interval
/// after it, so its rates are 0. A value that is not finite is left empty (never "nan").
/// saturated_joints joins the 1-based numbers of the joints sns held at a bound by '+' and is
/// empty when it held none.
class TrajectoryCsvWriter {
 public:
  /// `saturation`: write sns's two columns (trajectoryCsvHeader()).
  TrajectoryCsvWriter(const ArmModel& arm, TaskSpace space, std::ostream& out,
                      bool saturation = false);
  /// The instant in `column` of the history (a run's TrajectoryRecording::onStep column).
  void writeRow(const TrajectoryHistory& history, int column);

 private:
  std::ostream& out_;
  bool saturation_{false};
  std::string row_;  ///< Reused for every row: one write per row, no allocation once grown.
};

/// The bytes of a CSV of the problem's run with `rows` rows (header included), as
/// TrajectoryCsvWriter writes it, projected from one row it formats: every number with 12
/// significant digits between 0.01 and 0.1 (as the joint values, rates and positions of a
/// metre-sized arm mostly print), every task active and, for sns, the task met (s = 1) with no
/// joint saturated, as at most of its steps. An
/// estimate, for a free-space check and a progress message: the shipped scenes write within
/// a few per cent of it.
std::uintmax_t projectedTrajectoryCsvBytes(const RedundancyProblem& problem, long long rows);

/// Writes the header and one row per step kept in the result's history, with sns's columns
/// when the history records them.
void writeTrajectoryCsv(const ArmModel& arm, TaskSpace space, const TrajectoryResult& result,
                        std::ostream& out);

}  // namespace redlab
