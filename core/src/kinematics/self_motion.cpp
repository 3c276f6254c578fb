#include "redlab/kinematics/self_motion.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "redlab/kinematics/manipulability.h"

namespace redlab {
namespace {

// Unit null-space direction of J at q, signed to continue `previous` (or, at the start, with
// its largest entry positive). Empty when J is (nearly) rank-deficient.
Eigen::VectorXd nullDirection(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& previous) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (sigma.size() == 0 || sigma.minCoeff() < 1e-9 * std::max(1.0, sigma.maxCoeff()))
    return {};
  const Eigen::MatrixXd nullBasis = svd.matrixV().rightCols(jacobian.cols() - jacobian.rows());
  Eigen::VectorXd direction;
  if (previous.size() == jacobian.cols()) {
    // With more than one null direction, keep the one closest to the way we were going.
    direction = nullBasis * (nullBasis.transpose() * previous);
    if (direction.norm() < 1e-12)
      direction = nullBasis.col(0);
  } else {
    direction = nullBasis.col(0);
    Eigen::Index largest = 0;
    direction.cwiseAbs().maxCoeff(&largest);
    if (direction[largest] < 0.0)
      direction = -direction;
  }
  return direction.normalized();
}

// Walks one direction (sign = +1 or -1); appends postures and arc lengths.
void walk(const ArmModel& model, TaskSpace space, const Eigen::VectorXd& q0,
          const Eigen::VectorXd& goal, int steps, double step, double tolerance, double sign,
          std::vector<Eigen::VectorXd>& postures, std::vector<double>& lengths, double& worst,
          std::string& message) {
  constexpr int kCorrections = 8;
  Eigen::VectorXd q = q0;
  Eigen::VectorXd previous;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd x;
  double s = 0.0;
  for (int k = 0; k < steps; ++k) {
    endEffectorJacobian(model, q, space, jacobian);
    Eigen::VectorXd direction = nullDirection(jacobian, previous);
    if (direction.size() == 0) {
      message = "the path reaches a singular posture, where the self-motion changes";
      return;
    }
    if (previous.size() == 0)
      direction *= sign;
    Eigen::VectorXd next = q + step * direction;
    double error = std::numeric_limits<double>::infinity();
    for (int c = 0; c < kCorrections; ++c) {
      forwardKinematics(model, next, space, x);
      error = (goal - x).norm();
      if (error <= tolerance)
        break;
      endEffectorJacobian(model, next, space, jacobian);
      next += jacobian.completeOrthogonalDecomposition().solve(goal - x);
    }
    if (!(error <= tolerance) || !next.allFinite()) {
      message = "the corrector did not keep the end-effector in place";
      return;
    }
    s += (next - q).norm();
    previous = next - q;
    q = next;
    worst = std::max(worst, error);
    postures.push_back(q);
    lengths.push_back(sign * s);
  }
}

}  // namespace

SelfMotionPath traceSelfMotion(const ArmModel& model, TaskSpace space, const Eigen::VectorXd& q0,
                               int steps, double step, double tolerance) {
  checkPosture(model, q0);
  if (degreeOfRedundancy(model, space) < 1)
    throw std::invalid_argument("self-motion needs a redundant arm (n > m)");
  if (steps < 0 || !std::isfinite(step) || step <= 0.0)
    throw std::invalid_argument("self-motion: steps >= 0 and a step > 0 are needed");
  const Eigen::VectorXd goal = forwardKinematics(model, q0, space);
  std::vector<Eigen::VectorXd> back, ahead;
  std::vector<double> backLength, aheadLength;
  SelfMotionPath path;
  std::string backMessage, aheadMessage;
  walk(model, space, q0, goal, steps, step, tolerance, -1.0, back, backLength,
       path.largestTaskError, backMessage);
  walk(model, space, q0, goal, steps, step, tolerance, +1.0, ahead, aheadLength,
       path.largestTaskError, aheadMessage);
  const int count = static_cast<int>(back.size() + 1 + ahead.size());
  path.postures.resize(q0.size(), count);
  int column = 0;
  for (int i = static_cast<int>(back.size()) - 1; i >= 0; --i) {
    path.postures.col(column++) = back[i];
    path.arcLength.push_back(backLength[i]);
  }
  path.origin = column;
  path.postures.col(column++) = q0;
  path.arcLength.push_back(0.0);
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    path.postures.col(column++) = ahead[i];
    path.arcLength.push_back(aheadLength[i]);
  }
  path.message = !backMessage.empty() ? backMessage : aheadMessage;
  return path;
}

double manipulability(const ArmModel& model, TaskSpace space, const Eigen::VectorXd& q) {
  return manipulability(endEffectorJacobian(model, q, space));
}

int settlingIndex(const std::vector<double>& values, int start, bool maximize) {
  const int count = static_cast<int>(values.size());
  if (count == 0 || start < 0 || start >= count)
    return start;
  const auto better = [maximize](double a, double b) { return maximize ? a > b : a < b; };
  // Gradient projection goes the way the value improves, and stops where it stops improving.
  int direction = 0;
  if (start + 1 < count && better(values[start + 1], values[start]))
    direction = +1;
  else if (start > 0 && better(values[start - 1], values[start]))
    direction = -1;
  if (direction == 0)
    return start;
  int index = start;
  while (index + direction >= 0 && index + direction < count &&
         better(values[index + direction], values[index]))
    index += direction;
  return index;
}

}  // namespace redlab
