#include "redlab/motion/trajectory_path.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "redlab/math_constants.h"

namespace redlab {

namespace {

std::string wholeNumber(long long value) {
  return std::to_string(value);
}

}  // namespace

const char* pathTypeKey(PathType type) {
  switch (type) {
    case PathType::Line:
      return "line";
    case PathType::Polyline:
      return "polyline";
    case PathType::Circle:
      return "circle";
  }
  return "?";
}

const char* circleDirectionKey(CircleDirection direction) {
  return direction == CircleDirection::CounterClockwise ? "ccw" : "cw";
}

long long roundUpToCycles(long long intervals, int cycles) {
  if (cycles < 1)
    return intervals;
  const long long remainder = intervals % cycles;
  return remainder == 0 ? intervals : intervals + (cycles - remainder);
}

std::string cyclesMultipleProblem(long long intervals, int cycles) {
  if (cycles < 1 || intervals % cycles == 0)
    return {};
  // Each cycle must end on a step, so that the drift |q - q_1| is read at the cycle's end.
  const long long above = roundUpToCycles(intervals, cycles);
  const long long below = above - cycles;
  std::string nearest =
      below > 0 ? wholeNumber(below) + " or " + wholeNumber(above) : wholeNumber(above);
  return "N = " + wholeNumber(intervals) + " must be a multiple of K = " + wholeNumber(cycles) +
         ": " + nearest;
}

std::string cyclesRoundingNote(long long from, long long to, int cycles) {
  return "N = " + wholeNumber(from) + " rounded up to " + wholeNumber(to) +
         ", a multiple of K = " + wholeNumber(cycles) + ", so that each cycle ends on a step";
}

CircleFit fitCircleToReach(const Eigen::Vector2d& start, const Eigen::Vector2d& centre,
                           double inner, double outer) {
  CircleFit fit;
  fit.wantedRadius = (centre - start).norm();
  fit.radius = fit.wantedRadius;
  fit.centre = centre;
  if (!(fit.wantedRadius > 0.0))
    return fit;
  // c(rho) = x_1 + rho u. With s = x_1 and b = s.u: |c|^2 = |s|^2 + 2 rho b + rho^2.
  const Eigen::Vector2d u = (centre - start) / fit.wantedRadius;
  const double s2 = start.squaredNorm();
  const double b = start.dot(u);
  const auto fits = [&](double rho) {
    const double c = (start + rho * u).norm();
    const double slack = 1e-12 * (1.0 + std::sqrt(s2));  // rounding, not a margin
    return c + rho <= outer + slack && std::abs(c - rho) >= inner - slack;
  };
  double top = fit.wantedRadius;
  // |c| + rho = R  <=>  rho = (R^2 - |s|^2) / (2 (R + b)); |c| + rho never falls as rho grows.
  if (std::isfinite(outer) && outer + b > 0.0)
    top = std::min(top, std::max(0.0, (outer * outer - s2) / (2.0 * (outer + b))));
  if (inner > 0.0 && !fits(top)) {
    // |c| - rho never rises with rho, and rho - |c| stays below the inner radius up to `top`:
    // only the circles that keep the hole outside fit, up to |c| - rho = inner.
    const double denominator = 2.0 * (inner - b);
    if (denominator > 0.0)
      top = std::min(top, std::max(0.0, (s2 - inner * inner) / denominator));
  }
  if (top < fit.wantedRadius) {
    fit.radius = top;
    fit.centre = start + top * u;
    fit.shrunk = true;
  }
  return fit;
}

std::optional<PathIssue> findPathIssue(const TrajectoryPath& path, const Eigen::Vector2d& start,
                                       int intervals) {
  switch (path.type) {
    case PathType::Line:
      return std::nullopt;
    case PathType::Polyline: {
      if (path.points.empty())
        return PathIssue{"path.points", "a polyline needs at least one point after the start"};
      double length = 0.0;
      Eigen::Vector2d previous = start;
      for (const Eigen::Vector2d& point : path.points) {
        if (!point.allFinite())
          return PathIssue{"path.points", "must be finite numbers"};
        length += (point - previous).norm();
        previous = point;
      }
      if (!(length >= kMinPathSize))
        return PathIssue{"path.points",
                         "the polyline has zero length: every point is the start x_1 = f(q_1)"};
      return std::nullopt;
    }
    case PathType::Circle: {
      if (!path.centre.allFinite())
        return PathIssue{"path.centre", "must be finite numbers"};
      if (!((start - path.centre).norm() >= kMinPathSize))
        return PathIssue{"path.centre",
                         "the circle has zero radius: the centre is the start x_1 = f(q_1)"};
      if (path.cycles < 1)
        return PathIssue{"path.cycles",
                         "must be a whole number >= 1, got " + wholeNumber(path.cycles)};
      if (std::string problem = cyclesMultipleProblem(intervals, path.cycles); !problem.empty())
        return PathIssue{"trajectory.intervals", std::move(problem)};
      return std::nullopt;
    }
  }
  return std::nullopt;
}

PathReference::PathReference(const TrajectoryPath& path, const Eigen::Vector2d& start,
                             double period)
    : type_(path.type), period_(period) {
  if (type_ == PathType::Polyline) {
    vertices_.reserve(path.points.size() + 1);
    arcLength_.reserve(path.points.size() + 1);
    vertices_.push_back(start);
    arcLength_.push_back(0.0);
    for (const Eigen::Vector2d& point : path.points) {
      arcLength_.push_back(arcLength_.back() + (point - vertices_.back()).norm());
      vertices_.push_back(point);
    }
  } else if (type_ == PathType::Circle) {
    centre_ = path.centre;
    const Eigen::Vector2d offset = start - centre_;
    radius_ = offset.norm();
    startAngle_ = std::atan2(offset.y(), offset.x());
    const double sign = path.direction == CircleDirection::CounterClockwise ? 1.0 : -1.0;
    angularRate_ = sign * 2.0 * kPi * path.cycles / period;
  }
}

void PathReference::evaluate(double t, Eigen::Vector2d& position, Eigen::Vector2d& velocity) const {
  t = std::clamp(t, 0.0, period_);
  if (type_ == PathType::Circle) {
    const double theta = startAngle_ + angularRate_ * t;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    position = centre_ + radius_ * Eigen::Vector2d(c, s);
    velocity = radius_ * angularRate_ * Eigen::Vector2d(-s, c);
    return;
  }
  if (type_ != PathType::Polyline) {
    position.setZero();
    velocity.setZero();
    return;
  }
  const double total = arcLength_.back();
  const double s = t >= period_ ? total : total * t / period_;
  // The last vertex whose arc length is at most s: at a vertex, the segment that starts there.
  // A zero-length segment is skipped, since the next vertex has the same arc length.
  std::size_t i =
      static_cast<std::size_t>(std::upper_bound(arcLength_.begin(), arcLength_.end(), s) -
                               arcLength_.begin()) -
      1;
  // At s = L no segment starts: use the last one that has a length.
  const std::size_t segments = vertices_.size() - 1;
  if (i >= segments)
    i = segments - 1;
  while (i > 0 && arcLength_[i + 1] == arcLength_[i])
    --i;
  const double segmentLength = arcLength_[i + 1] - arcLength_[i];
  const Eigen::Vector2d direction = (vertices_[i + 1] - vertices_[i]) / segmentLength;
  position = vertices_[i] + (s - arcLength_[i]) * direction;
  velocity = direction * (total / period_);
}

Eigen::Vector2d PathReference::position(double t) const {
  Eigen::Vector2d position, velocity;
  evaluate(t, position, velocity);
  return position;
}

Eigen::Vector2d PathReference::velocity(double t) const {
  Eigen::Vector2d position, velocity;
  evaluate(t, position, velocity);
  return velocity;
}

Eigen::Vector2d PathReference::end() const {
  if (type_ == PathType::Polyline)
    return vertices_.back();
  if (type_ == PathType::Circle)
    return position(period_);
  return Eigen::Vector2d::Zero();
}

double PathReference::length() const {
  if (type_ == PathType::Polyline)
    return arcLength_.back();
  if (type_ == PathType::Circle)
    return std::abs(angularRate_) * period_ * radius_;
  return 0.0;
}

std::vector<Eigen::Vector2d> pathOutline(const TrajectoryPath& path, const Eigen::Vector2d& start) {
  std::vector<Eigen::Vector2d> outline;
  switch (path.type) {
    case PathType::Line:
      break;
    case PathType::Polyline:
      outline.push_back(start);
      outline.insert(outline.end(), path.points.begin(), path.points.end());
      break;
    case PathType::Circle: {
      const Eigen::Vector2d arm = start - path.centre;
      const double radius = arm.norm();
      if (!(radius > 0.0)) {
        outline.push_back(start);
        break;
      }
      const double startAngle = std::atan2(arm.y(), arm.x());
      const double sign = path.direction == CircleDirection::Clockwise ? -1.0 : 1.0;
      constexpr int kDegrees = 360;
      for (int degree = 0; degree <= kDegrees; ++degree) {
        const double angle = startAngle + sign * 2.0 * kPi * degree / kDegrees;
        outline.push_back(path.centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      }
      break;
    }
  }
  return outline;
}

}  // namespace redlab
