#pragma once
/// \file
/// Where tracking a path stops being stable. Along a polyline or circle step 3 plans
/// x-dot_d + K_p (x_d - x); with the method tracking it, the path error e obeys e-dot = -K_p e,
/// and an integrator of step 5 multiplies e by R(-K_p dt) at every step, R being its stability
/// function. The error decays only while |R| < 1: up to K_p dt = 2 for Euler (R(z) = 1 + z) and
/// up to about 2.785 for classical RK4 (R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24; Hairer & Wanner,
/// "Solving Ordinary Differential Equations II", Sec. IV.2). At or past the limit the error
/// grows from step to step and the run diverges, so such a plan is refused.

#include <string>

#include "redlab/motion/trajectory.h"

namespace redlab {

/// The real-axis stability bound of classical RK4: the x > 0 with R(-x) = 1, that is the real
/// root of x^3 - 4 x^2 + 12 x - 24 = 0 (R(z) - 1 = z (z^3 + 4 z^2 + 12 z + 24) / 24), found by
/// Newton's method; R stays positive on the real line, so R(-x) = -1 has no root.
double rungeKutta4StabilityBound();

/// The largest K_p dt (exclusive) at which `integrator` still damps a path error: 2 for Euler,
/// rungeKutta4StabilityBound() for RK4.
double pathGainStabilityBound(Integrator integrator);

/// K_p dt = pathGain T / N of the plan.
double pathGainStep(const TrajectoryPlan& plan);

/// Why the plan's path cannot be tracked stably: "K_p·Δt = 25 ≥ 2; lower path_gain or raise
/// N" when K_p dt is at or past its integrator's bound; empty for a line (which has no K_p) and
/// for a stable gain. The scenario reader, `run --steps/--integrator`, the session's plan and
/// path edits and the run's divergence stop all word it through here.
std::string pathGainProblem(const TrajectoryPlan& plan);

}  // namespace redlab
