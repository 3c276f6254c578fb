#pragma once
/// \file
/// The additional task chosen with --extra, its desired rate (--zdot) and weights (--wc).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cli/rates_options.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab::cli {

/// The names --extra accepts.
std::vector<std::string> extraTaskNames();

/// The additional task of `options` evaluated at q; a block of zero rows without --extra.
/// Throws InputError for an unknown task, --zdot or --wc without --extra, wrong counts and
/// negative weights.
TaskBlock buildExtraTask(const RatesOptions& options, const ArmModel& arm,
                         const Eigen::VectorXd& q);

}  // namespace redlab::cli
