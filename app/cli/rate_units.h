#pragma once
/// \file
/// Units of what the CLI prints: prismatic joints move in m (m/s), revolute ones in rad (rad/s).

#include <string>
#include <vector>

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

}  // namespace redlab::cli
