#pragma once
/// \file
/// Units of the rates the CLI prints: prismatic joints move in m/s, revolute ones in rad/s.

#include <string>
#include <vector>

#include "redlab/arm_model.h"
#include "redlab/kinematics.h"

namespace redlab::cli {

/// One unit per joint of `arm`.
std::vector<std::string> jointRateUnits(const ArmModel& arm);

/// One unit per task coordinate: m/s for x1, x2 and rad/s for the orientation of a pose.
std::vector<std::string> taskRateUnits(TaskSpace space);

}  // namespace redlab::cli
