#include "redlab/kinematics/kinematics.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "finite_values.h"
#include "kinematics/kinematics_detail.h"

namespace redlab {

namespace {

void checkLink(const ArmModel& model, int link) {
  if (link < 0 || link >= model.dof())
    throw std::invalid_argument("link index " + std::to_string(link) + " is outside 0.." +
                                std::to_string(model.dof() - 1));
}

// The messages are built out of line, so that the check itself stays a few instructions that
// the kinematics below inline: they run it at every step of a run.
[[noreturn]] void throwPostureSizeMismatch(const ArmModel& model, Eigen::Index size) {
  throw std::invalid_argument("posture has " + std::to_string(size) + " entries, the arm has " +
                              std::to_string(model.dof()) + " joints");
}

[[noreturn]] void throwNonFinitePosture() {
  throw std::invalid_argument("posture contains NaN or infinite values");
}

// checkPosture() for the functions below: forced inline, since a run builds J_e at every step
// and a call for three comparisons costs as much as they do.
[[gnu::always_inline]] inline void checkPostureHere(const ArmModel& model,
                                                    const Eigen::VectorXd& q) {
  if (q.size() != model.dof())
    throwPostureSizeMismatch(model, q.size());
  if (!detail::allFiniteValues(q))
    throwNonFinitePosture();
}

}  // namespace

void checkPosture(const ArmModel& model, const Eigen::VectorXd& q) {
  checkPostureHere(model, q);
}

void framePoints(const ArmModel& model, const Eigen::VectorXd& q, Eigen::Matrix2Xd& points) {
  checkPosture(model, q);
  points.resize(2, model.dof() + 1);
  detail::walkChain(model, q, [&](int i, double x, double y, double, double, double) {
    points(0, i) = x;
    points(1, i) = y;
  });
}

Eigen::Matrix2Xd framePoints(const ArmModel& model, const Eigen::VectorXd& q) {
  Eigen::Matrix2Xd points;
  framePoints(model, q, points);
  return points;
}

double linkAngle(const ArmModel& model, const Eigen::VectorXd& q, int link) {
  checkPosture(model, q);
  checkLink(model, link);
  double angle = 0.0;
  for (int i = 0; i <= link; ++i)
    if (model.joints[i].type == JointType::Revolute)
      angle += q[i];
  return angle;
}

double linkLength(const ArmModel& model, const Eigen::VectorXd& q, int link) {
  checkPosture(model, q);
  checkLink(model, link);
  const Joint& joint = model.joints[link];
  return joint.type == JointType::Prismatic ? joint.length + q[link] : joint.length;
}

double endEffectorOrientation(const ArmModel& model, const Eigen::VectorXd& q) {
  checkPosture(model, q);
  double angle = 0.0;
  for (int i = 0; i < model.dof(); ++i)
    if (model.joints[i].type == JointType::Revolute)
      angle += q[i];
  return angle;
}

void forwardKinematics(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                       Eigen::VectorXd& x) {
  checkPosture(model, q);
  x.resize(taskDimension(space));
  detail::walkChain(model, q, [&](int i, double px, double py, double angle, double, double) {
    if (i == model.dof()) {
      x[0] = px;
      x[1] = py;
      if (space == TaskSpace::PositionOrientation)
        x[2] = angle;
    }
  });
}

Eigen::VectorXd forwardKinematics(const ArmModel& model, const Eigen::VectorXd& q,
                                  TaskSpace space) {
  Eigen::VectorXd x;
  forwardKinematics(model, q, space, x);
  return x;
}

namespace {

// J_e at q; the walk that builds it also ends at the tip, so the pose comes for free. The
// callers check q. The walk of walkChain() is written out here: every step of a run builds
// J_e, and for a few joints the generic visitor's per-frame tests and the dynamic matrix's
// indexing cost as much as the arithmetic.
void jacobianAndTip(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                    Eigen::MatrixXd& jacobian, Eigen::Vector3d& tip) {
  const int n = model.dof();
  const Eigen::Index m = taskDimension(space);
  if (jacobian.rows() != m || jacobian.cols() != n)
    jacobian.resize(m, n);
  const Joint* joints = model.joints.data();
  const double* angles = q.data();
  // First pass: column j (at j * m, column-major) gets joint j's position (revolute) or its
  // axis (prismatic). The tip is only known at the end, so revolute columns are finished
  // afterwards: column j of a revolute joint is z x (p_tip - p_j) = [-(y_tip - y_j), x_tip - x_j].
  double* column = jacobian.data();
  double angle = 0.0;
  double c = 1.0;
  double s = 0.0;
  double x = 0.0;
  double y = 0.0;
  for (int i = 0; i < n; ++i, column += m) {
    double advance = joints[i].length;
    if (joints[i].type == JointType::Revolute) {
      angle += angles[i];
      c = std::cos(angle);
      s = std::sin(angle);
      column[0] = x;
      column[1] = y;
    } else {
      advance += angles[i];
      column[0] = c;
      column[1] = s;
    }
    x += advance * c;
    y += advance * s;
  }
  tip[0] = x;
  tip[1] = y;
  tip[2] = angle;
  column = jacobian.data();
  for (int j = 0; j < n; ++j, column += m) {
    const bool revolute = joints[j].type == JointType::Revolute;
    if (revolute) {
      const double jointX = column[0];
      column[0] = column[1] - y;
      column[1] = x - jointX;
    }
    if (m == 3)
      column[2] = revolute ? 1.0 : 0.0;
  }
}

}  // namespace

void endEffectorJacobian(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                         Eigen::MatrixXd& jacobian) {
  checkPostureHere(model, q);
  Eigen::Vector3d tip;
  jacobianAndTip(model, q, space, jacobian, tip);
}

namespace detail {

void endEffectorJacobianAndPose(const ArmModel& model, const Eigen::VectorXd& q, TaskSpace space,
                                Eigen::MatrixXd& jacobian, Eigen::VectorXd& x) {
  Eigen::Vector3d tip;
  jacobianAndTip(model, q, space, jacobian, tip);
  x.resize(taskDimension(space));
  x = tip.head(x.size());
}

}  // namespace detail

Eigen::MatrixXd endEffectorJacobian(const ArmModel& model, const Eigen::VectorXd& q,
                                    TaskSpace space) {
  Eigen::MatrixXd jacobian;
  endEffectorJacobian(model, q, space, jacobian);
  return jacobian;
}

Eigen::MatrixXd framePointJacobian(const ArmModel& model, const Eigen::VectorXd& q, int k) {
  checkPosture(model, q);
  if (k < 0 || k > model.dof())
    throw std::invalid_argument("frame point index " + std::to_string(k) + " is outside 0.." +
                                std::to_string(model.dof()));
  if (k == model.dof())
    return endEffectorJacobian(model, q, TaskSpace::Position);
  // x_{k+1} is the start of link k: joints 0..k-1 move it, later joints do not.
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(2, model.dof());
  if (k == 0)
    return jacobian;
  const double s = linkLength(model, q, k - 1);
  linkPointJacobian(model, q, k - 1, s, jacobian);
  if (model.joints[k - 1].type == JointType::Prismatic) {
    const double angle = linkAngle(model, q, k - 1);
    jacobian(0, k - 1) = std::cos(angle);
    jacobian(1, k - 1) = std::sin(angle);
  }
  return jacobian;
}

void linkPointJacobian(const ArmModel& model, const Eigen::VectorXd& q, int link, double s,
                       Eigen::MatrixXd& jacobian) {
  checkPosture(model, q);
  checkLink(model, link);
  if (!std::isfinite(s))
    throw std::invalid_argument("point distance is not finite");
  const int n = model.dof();
  jacobian.setZero(2, n);
  double pointX = 0.0;
  double pointY = 0.0;
  detail::walkChain(model, q, [&](int i, double px, double py, double, double c, double sn) {
    if (i > link)
      return;
    if (model.joints[i].type == JointType::Revolute) {
      jacobian(0, i) = px;
      jacobian(1, i) = py;
    } else if (i < link) {
      jacobian(0, i) = c;
      jacobian(1, i) = sn;
    }
    if (i == link) {
      pointX = px + s * c;
      pointY = py + s * sn;
    }
  });
  for (int j = 0; j <= link; ++j) {
    if (model.joints[j].type != JointType::Revolute)
      continue;
    const double px = jacobian(0, j);
    const double py = jacobian(1, j);
    jacobian(0, j) = -(pointY - py);
    jacobian(1, j) = pointX - px;
  }
}

Eigen::MatrixXd linkPointJacobian(const ArmModel& model, const Eigen::VectorXd& q, int link,
                                  double s) {
  Eigen::MatrixXd jacobian;
  linkPointJacobian(model, q, link, s, jacobian);
  return jacobian;
}

}  // namespace redlab
