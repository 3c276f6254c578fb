#pragma once
/// \file
/// The self-motion manifold of a redundant arm: the postures that keep the end-effector where
/// it is (the null space of J_e integrated, Sec. 2.2.1), traced by predictor-corrector steps,
/// and the costs a lecture plots along it (joint-range cost Eq. 2.88, manipulability,
/// clearance to the obstacles).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab {

/// Postures along the manifold through q0, in order of joint-space arc length s (0 at q0).
struct SelfMotionPath {
  std::vector<double> arcLength{};  ///< s of each posture (rad or m of joint-space length)
  Eigen::MatrixXd postures{};       ///< n x count; column `origin` is q0
  int origin{0};
  double largestTaskError{0.0};  ///< max |f(q) - f(q0)| over the path (m, rad)
  std::string message{};         ///< Why the path stops short, if it does.
  int size() const { return static_cast<int>(arcLength.size()); }
};

/// Traces `steps` steps of length `step` each way from q0: predict along the unit null-space
/// direction of J_e (its sign kept continuous), then correct with q += J^+ (f(q0) - f(q)) until
/// the task error is below `tolerance`. Stops a direction early at a singularity, where the
/// null space changes dimension, or when the corrector does not converge. Throws
/// std::invalid_argument when the arm is not redundant for the task space (n <= m).
SelfMotionPath traceSelfMotion(const ArmModel& model, TaskSpace space, const Eigen::VectorXd& q0,
                               int steps, double step, double tolerance = 1e-10);

/// Manipulability w = sqrt(det(J_e J_e^T)), the product of J_e's singular values.
double manipulability(const ArmModel& model, TaskSpace space, const Eigen::VectorXd& q);

/// Where gradient projection would settle along a sampled curve: from `start`, step toward
/// lower values (or higher, with `maximize`) while the value improves. Returns that index.
int settlingIndex(const std::vector<double>& values, int start, bool maximize);

}  // namespace redlab
