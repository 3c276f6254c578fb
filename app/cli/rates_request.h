#pragma once
/// \file
/// A checked `rates` problem: everything VelocityResolver::resolve() needs, plus what to print.

#include <Eigen/Core>

#include "cli/rates_options.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"

namespace redlab::cli {

struct RatesRequest {
  ArmModel arm{};
  TaskSpace taskSpace{TaskSpace::Position};
  Eigen::VectorXd q{};
  Eigen::VectorXd taskRate{};  ///< x-dot^d
  /// Method and its parameters. For config the weights are always filled in (defaults
  /// included) so the report can show the W matrices that were used.
  ResolverSettings settings{};
  TaskBlock extra{};            ///< The additional task at q; zero rows without --extra.
  Eigen::VectorXd secondary{};  ///< v of the null-space method; empty means zero.
  bool verbose{false};
  bool json{false};
};

/// Checks `options` and turns them into a request. Throws InputError naming the first flag
/// that is wrong; nothing is solved here.
RatesRequest buildRatesRequest(const RatesOptions& options);

}  // namespace redlab::cli
