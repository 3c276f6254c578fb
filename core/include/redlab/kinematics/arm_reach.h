#pragma once
/// \file
/// How far from the base an arm's tip can be: the annulus inner <= |x| <= outer that bounds its
/// workspace whatever the posture. The scenario reader refuses targets outside it, and the app
/// shrinks a circle into it (fitCircleToReach(), trajectory_path.h), so both use this one bound.

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"

namespace redlab {

/// Distances (m) from the base that bound the tip over all postures.
struct ReachAnnulus {
  double inner{0.0};  ///< No posture brings the tip nearer the base (0 for most arms).
  double outer{0.0};  ///< No posture takes it farther (+infinity with an unlimited slide).
};

/// The annulus of `arm`. Outer: every revolute link's length plus each prismatic link's largest
/// |l + q| within its limits (unbounded when a side is unlimited). Inner, for revolute-only
/// chains: max(0, 2 l_max - L), since the longest link cannot fold back further than the others
/// reach (the planar chain's annulus, Gupta and Roth 1982); 0 with a prismatic joint. Revolute
/// limits are not used, so the bound only rules out points that no posture reaches.
ReachAnnulus reachAnnulus(const ArmModel& arm);

}  // namespace redlab
