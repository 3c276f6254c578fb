#pragma once
/// \file
/// How large the joint circles are drawn. The style's radius suits arms of a few links; a
/// 32-joint arm fitted to the canvas has links of a few pixels, which circles of that radius
/// would cover end to end, so the radius shrinks with the shortest link on screen.

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"

namespace redlab::gui {

class ViewTransform;

/// The smallest radius a joint circle is drawn with (px): below it the ring is no longer seen.
inline constexpr double kMinJointRadius = 2.5;

/// The joint radius (px) for links whose shortest on-screen length is `shortestLink` px:
/// `preferred`, or less so that the two circles at a link's ends cover at most half of it
/// (2 r <= L / 2), never below kMinJointRadius. A shortest length of 0 or less (a zero-length
/// link, whose joints coincide) leaves `preferred`.
double jointRadius(double preferred, double shortestLink);

/// jointRadius() for `arm` at posture `q` as `view` shows it: the shortest link of non-zero
/// length on screen.
double jointRadius(double preferred, const ArmModel& arm, const Eigen::VectorXd& q,
                   const ViewTransform& view);

}  // namespace redlab::gui
