#pragma once
/// \file
/// Forward and differential kinematics of a planar chain (Eq. 2.1, 2.2, 2.14, 2.110).
///
/// All functions are free functions of (model, q). Sizes are checked at the boundary: q must
/// have model.dof() entries, otherwise std::invalid_argument is thrown.
///
/// Frame points are numbered as in the book: x_1 is the base, x_{i+1} the end of link i, so an
/// n-joint arm has points x_1 ... x_{n+1} and x_{n+1} is the end-effector. In code the points are
/// the columns 0 ... n of a 2 x (n + 1) matrix.

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"

namespace redlab {

/// What the main task x contains: the tip position (m = 2) or position and orientation (m = 3).
enum class TaskSpace { Position, PositionOrientation };

/// Task dimension m of a task space.
inline int taskDimension(TaskSpace space) {
  return space == TaskSpace::Position ? 2 : 3;
}

/// Degree of redundancy r = n - m (may be zero or negative for arms that are not redundant).
inline int degreeOfRedundancy(const ArmModel& model, TaskSpace space) {
  return model.dof() - taskDimension(space);
}

/// Positions of all frame points x_1 ... x_{n+1}, written into the 2 x (n + 1) matrix `points`.
void framePoints(const ArmModel& model, const Eigen::VectorXd& q, Eigen::Matrix2Xd& points);
/// Convenience form of framePoints() that allocates its result.
Eigen::Matrix2Xd framePoints(const ArmModel& model, const Eigen::VectorXd& q);

/// Absolute direction angle of link i (0-based), i.e. the sum of revolute angles up to joint i.
double linkAngle(const ArmModel& model, const Eigen::VectorXd& q, int link);

/// Current length of link i (0-based): l_i, plus q_i for a prismatic joint.
double linkLength(const ArmModel& model, const Eigen::VectorXd& q, int link);

/// End-effector orientation: the sum of the revolute joint angles (rad).
double endEffectorOrientation(const ArmModel& model, const Eigen::VectorXd& q);

/// Forward kinematics x = f(q) (Eq. 2.1) of the end-effector in the chosen task space.
Eigen::VectorXd forwardKinematics(const ArmModel& model, const Eigen::VectorXd& q,
                                  TaskSpace space = TaskSpace::Position);
/// As above, into `x`, reusing its storage when it has the size already.
void forwardKinematics(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                       Eigen::VectorXd& x);

/// Analytic end-effector Jacobian J_e (m x n) of Eq. 2.2, written into `jacobian`.
/// For the PRR arm this is Eq. 2.14. Reuses `jacobian`'s storage when it already has the size.
void endEffectorJacobian(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                         Eigen::MatrixXd& jacobian);
/// Convenience form of endEffectorJacobian() that allocates its result.
Eigen::MatrixXd endEffectorJacobian(const ArmModel& model, const Eigen::VectorXd& q,
                                    TaskSpace space = TaskSpace::Position);

/// Jacobian (2 x n) of the frame point x_{k+1} (k = 0 ... n; k = n is the end-effector).
Eigen::MatrixXd framePointJacobian(const ArmModel& model, const Eigen::VectorXd& q, int k);

/// Jacobian (2 x n) of the material point at distance `s` from the start of link i (0-based),
/// as needed for the critical point of Eq. 2.110. The point is carried by the link: joints
/// before the link move it, a revolute joint i turns it about x_i, and a prismatic joint i does
/// not move it (it only lengthens the link beyond the point). For Example 2.9 this is Eq. 2.117.
void linkPointJacobian(const ArmModel& model, const Eigen::VectorXd& q, int link, double s,
                       Eigen::MatrixXd& jacobian);
Eigen::MatrixXd linkPointJacobian(const ArmModel& model, const Eigen::VectorXd& q, int link,
                                  double s);

/// Throws std::invalid_argument unless q has model.dof() finite entries.
void checkPosture(const ArmModel& model, const Eigen::VectorXd& q);

}  // namespace redlab
