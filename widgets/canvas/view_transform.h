#pragma once
/// \file
/// The map between the canvas's pixels and the scene's metres: a uniform scale with y up, and
/// an offset that pans. Kept apart from the widget so hit tests and drawing share one map.

#include <QPointF>
#include <QRectF>

#include <Eigen/Core>

namespace redlab::gui {

class ViewTransform {
 public:
  /// Pixels per metre.
  double scale() const { return scale_; }
  /// Pixel position of the world origin.
  QPointF origin() const { return origin_; }

  QPointF toPixels(const Eigen::Vector2d& p) const {
    return {origin_.x() + scale_ * p.x(), origin_.y() - scale_ * p.y()};
  }
  Eigen::Vector2d toWorld(const QPointF& pixel) const {
    return {(pixel.x() - origin_.x()) / scale_, (origin_.y() - pixel.y()) / scale_};
  }
  double toPixels(double metres) const { return scale_ * metres; }
  double toWorld(double pixels) const { return pixels / scale_; }

  void pan(const QPointF& pixels) { origin_ += pixels; }
  /// Zooms by `factor` keeping the world point under `pixel` in place.
  void zoom(double factor, const QPointF& pixel) {
    const Eigen::Vector2d anchor = toWorld(pixel);
    scale_ = qBound(kMinScale, scale_ * factor, kMaxScale);
    const QPointF moved = toPixels(anchor);
    origin_ += pixel - moved;
  }
  /// Shows the world rectangle [min, max] centred in a viewport of `size` pixels.
  void fit(const Eigen::Vector2d& min, const Eigen::Vector2d& max, const QSizeF& size) {
    fit(min, max, QRectF(QPointF(0.0, 0.0), size));
  }
  /// Shows the world rectangle [min, max] centred in the pixel rectangle `area` (part of the
  /// viewport, e.g. the part the legend leaves free).
  void fit(const Eigen::Vector2d& min, const Eigen::Vector2d& max, const QRectF& area) {
    const Eigen::Vector2d extent = (max - min).cwiseMax(Eigen::Vector2d::Constant(1e-3));
    scale_ = qBound(kMinScale, std::min(area.width() / extent.x(), area.height() / extent.y()),
                    kMaxScale);
    const Eigen::Vector2d centre = 0.5 * (min + max);
    origin_ =
        QPointF(area.center().x() - scale_ * centre.x(), area.center().y() + scale_ * centre.y());
  }

 private:
  static constexpr double kMinScale = 5.0;      // a 200 m wide scene on a 1000 px canvas
  static constexpr double kMaxScale = 50000.0;  // 1 mm = 50 px
  double scale_{400.0};
  QPointF origin_{100.0, 400.0};
};

}  // namespace redlab::gui
