#include "redlab/kinematics/arm_reach.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace redlab {

ReachAnnulus reachAnnulus(const ArmModel& arm) {
  ReachAnnulus annulus;
  double longest = 0.0;
  for (const Joint& joint : arm.joints) {
    longest = std::max(longest, joint.length);
    if (joint.type == JointType::Revolute) {
      annulus.outer += joint.length;
      continue;
    }
    if (!joint.limits || !joint.limits->twoSided()) {
      annulus.outer = std::numeric_limits<double>::infinity();
      continue;
    }
    annulus.outer += std::max(std::abs(joint.length + joint.limits->lower),
                              std::abs(joint.length + joint.limits->upper));
  }
  if (arm.revoluteCount() == arm.dof())
    annulus.inner = std::max(0.0, 2.0 * longest - arm.totalLength());
  return annulus;
}

}  // namespace redlab
