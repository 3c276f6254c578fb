#include "canvas/path_handles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/view_transform.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {
namespace {

double pixelsBetween(const QPointF& a, const QPointF& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

const TrajectoryPath& scenePath(const SceneDocument& document) {
  return document.scenario().plan.path;
}

QString formatPoint(const Eigen::Vector2d& p) {
  return QString("(%1, %2) m").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3);
}

}  // namespace

Eigen::Vector2d circleFarPoint(const TrajectoryPath& path, const Eigen::Vector2d& start) {
  return 2.0 * path.centre - start;
}

// ---- Polyline points ----------------------------------------------------------------------

double PathVertexHandle::distance(const QPointF& pixel) const {
  const TrajectoryPath& path = scenePath(document());
  if (path.type != PathType::Polyline || index_ >= static_cast<int>(path.points.size()))
    return std::numeric_limits<double>::infinity();
  return pixelsBetween(pixel, view().toPixels(path.points[index_]));
}

void PathVertexHandle::press(const QPointF& pixel, CanvasRequests&) {
  const TrajectoryPath& path = scenePath(document());
  if (index_ < static_cast<int>(path.points.size()))
    grabOffset_ = path.points[index_] - view().toWorld(pixel);
}

void PathVertexHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  TrajectoryPath path = scenePath(document());
  if (path.type != PathType::Polyline || index_ >= static_cast<int>(path.points.size()))
    return;  // the path changed under the drag (an undo)
  path.points[index_] = view().toWorld(pixel) + grabOffset_;
  requests.setPath(path);
}

QString PathVertexHandle::describe() const {
  const TrajectoryPath& path = scenePath(document());
  if (index_ >= static_cast<int>(path.points.size()))
    return {};
  return QString("  |  path point %1 of %2 = %3: drag it")
      .arg(index_ + 1)
      .arg(path.points.size())
      .arg(formatPoint(path.points[index_]));
}

// ---- The circle ---------------------------------------------------------------------------

double CircleCentreHandle::distance(const QPointF& pixel) const {
  const TrajectoryPath& path = scenePath(document());
  if (path.type != PathType::Circle)
    return std::numeric_limits<double>::infinity();
  return pixelsBetween(pixel, view().toPixels(path.centre));
}

void CircleCentreHandle::press(const QPointF& pixel, CanvasRequests&) {
  grabOffset_ = scenePath(document()).centre - view().toWorld(pixel);
}

void CircleCentreHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  TrajectoryPath path = scenePath(document());
  if (path.type != PathType::Circle)
    return;
  path.centre = view().toWorld(pixel) + grabOffset_;
  requests.setPath(path);
}

QString CircleCentreHandle::describe() const {
  const TrajectoryPath& path = scenePath(document());
  const double radius = (document().session().pathStart() - path.centre).norm();
  return QString("  |  circle centre c = %1, radius |x_1 - c| = %2 m, %3 cycle(s): drag it")
      .arg(formatPoint(path.centre))
      .arg(radius, 0, 'f', 3)
      .arg(path.cycles);
}

double CircleRadiusHandle::distance(const QPointF& pixel) const {
  const TrajectoryPath& path = scenePath(document());
  if (path.type != PathType::Circle)
    return std::numeric_limits<double>::infinity();
  return pixelsBetween(pixel,
                       view().toPixels(circleFarPoint(path, document().session().pathStart())));
}

void CircleRadiusHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  TrajectoryPath path = scenePath(document());
  if (path.type != PathType::Circle)
    return;
  path.centre = 0.5 * (document().session().pathStart() + view().toWorld(pixel));
  requests.setPath(path);
}

QString CircleRadiusHandle::describe() const {
  const TrajectoryPath& path = scenePath(document());
  const double radius = (document().session().pathStart() - path.centre).norm();
  return QString("  |  circle through x_1, radius %1 m: drag to resize it about x_1")
      .arg(radius, 0, 'f', 3);
}

// ---- Link lengths -------------------------------------------------------------------------

namespace {

// How far past its link's end the handle of `link` sits (m): only the last link's is moved off.
double clearance(const ArmModel& model, const ViewTransform& view, int link) {
  return link == model.dof() - 1 ? view.toWorld(LinkLengthHandle::kTipClearance) : 0.0;
}

}  // namespace

Eigen::Vector2d LinkLengthHandle::position(const SceneDocument& document, const ViewTransform& view,
                                           int link) {
  const ArmModel& model = document.model();
  const Eigen::VectorXd& q = document.posture();
  const double angle = linkAngle(model, q, link);
  return framePoints(model, q).col(link + 1) +
         clearance(model, view, link) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

double LinkLengthHandle::distance(const QPointF& pixel) const {
  if (link_ >= document().model().dof())
    return std::numeric_limits<double>::infinity();
  return pixelsBetween(pixel, view().toPixels(position(document(), view(), link_)));
}

void LinkLengthHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  const ArmModel& model = document().model();
  if (link_ >= model.dof())
    return;
  const Eigen::VectorXd& q = document().posture();
  const Eigen::Vector2d start = framePoints(model, q).col(link_);
  const double angle = linkAngle(model, q, link_);
  const Eigen::Vector2d along(std::cos(angle), std::sin(angle));
  // The mouse projected on the link's line, less the handle's distance past the link's end; a
  // prismatic link's slide q_i is not its length.
  double length = (view().toWorld(pixel) - start).dot(along) - clearance(model, view(), link_);
  if (model.joints[link_].type == JointType::Prismatic)
    length -= q[link_];
  requests.setLinkLength(link_, std::max(0.0, length));
}

QString LinkLengthHandle::describe() const {
  const ArmModel& model = document().model();
  if (link_ >= model.dof())
    return {};
  return QString("  |  link %1: l%1 = %2 m: drag along the link to change its length")
      .arg(link_ + 1)
      .arg(model.joints[link_].length, 0, 'f', 3);
}

}  // namespace redlab::gui
