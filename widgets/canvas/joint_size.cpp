#include "canvas/joint_size.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/view_transform.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {

double jointRadius(double preferred, double shortestLink) {
  if (!(shortestLink > 0.0) || shortestLink == std::numeric_limits<double>::infinity())
    return preferred;
  return std::clamp(0.25 * shortestLink, std::min(kMinJointRadius, preferred), preferred);
}

double jointRadius(double preferred, const ArmModel& arm, const Eigen::VectorXd& q,
                   const ViewTransform& view) {
  if (q.size() != arm.dof())
    return preferred;
  const Eigen::Matrix2Xd points = framePoints(arm, q);
  double shortest = std::numeric_limits<double>::infinity();
  for (int i = 0; i + 1 < points.cols(); ++i) {
    const QPointF a = view.toPixels(Eigen::Vector2d(points.col(i)));
    const QPointF b = view.toPixels(Eigen::Vector2d(points.col(i + 1)));
    const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
    // A zero-length link (the PRR's first) puts two joints on one point: nothing to swallow.
    if (length > 1e-6)
      shortest = std::min(shortest, length);
  }
  return jointRadius(preferred, shortest);
}

}  // namespace redlab::gui
