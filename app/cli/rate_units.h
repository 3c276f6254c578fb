#pragma once
/// \file
/// Units of what the CLI prints: prismatic joints move in m (m/s), revolute ones in rad (rad/s).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::cli {

/// One unit per joint of `arm`.
std::vector<std::string> jointRateUnits(const ArmModel& arm);

/// One unit per task coordinate: m/s for x1, x2 and rad/s for the orientation of a pose.
std::vector<std::string> taskRateUnits(TaskSpace space);

/// One unit per joint position: m or rad.
std::vector<std::string> jointPositionUnits(const ArmModel& arm);

/// One unit per task coordinate: m for x1, x2 and rad for the orientation of a pose.
std::vector<std::string> taskPositionUnits(TaskSpace space);

/// "q1 = 0.2830 m, q2 = 0.2040 rad": each entry numbered from 1 after `prefix`, in the book's
/// 4 decimals, with its unit (one per entry).
std::string namedValues(const std::string& prefix, const Eigen::VectorXd& values,
                        const std::vector<std::string>& units);

}  // namespace redlab::cli
