// ArmCanvas's banner: a refused edit or a failing method shown over the canvas, placed where it
// hides least of the arm (CanvasLayout::bannerRect()), held, then faded.
#include <QVariantAnimation>

#include <algorithm>
#include <vector>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_layout.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {

QRectF ArmCanvas::bannerRect() const {
  if (bannerText_.isEmpty())
    return {};
  // What the banner should not hide: points along the links; the joints, the tip and the
  // target (or the x-dot arrow) most of all.
  const Eigen::Matrix2Xd points = framePoints(document_.model(), document_.posture());
  std::vector<QPointF> links;
  std::vector<QPointF> marks;
  constexpr int kPerLink = 8;
  for (int k = 0; k < points.cols(); ++k) {
    marks.push_back(view_.toPixels(points.col(k)));
    for (int s = 1; s < kPerLink && k + 1 < points.cols(); ++s)
      links.push_back(view_.toPixels(points.col(k) + (points.col(k + 1) - points.col(k)) *
                                                         (static_cast<double>(s) / kPerLink)));
  }
  marks.push_back(document_.mode() == RunMode::Rates ? taskRatePixel() : targetPixel());
  const CanvasLayout furniture = layout();
  std::vector<QRectF> keepOut = {furniture.scaleBar(view_).box};
  if (overlays_.legend)
    keepOut.push_back(legendRect());
  return furniture.bannerRect(bannerText_, keepOut, links, marks);
}

void ArmCanvas::setBannerTimes(int holdMs, int fadeMs) {
  bannerHoldMs_ = std::max(0, holdMs);
  bannerFadeMs_ = std::max(1, fadeMs);
}

void ArmCanvas::showBanner(const QString& text) {
  bannerFade_->stop();
  bannerText_ = text;
  bannerOpacity_ = text.isEmpty() ? 0.0 : 1.0;
  update();
  if (text.isEmpty())
    return;
  const int total = bannerHoldMs_ + bannerFadeMs_;
  bannerFade_->setDuration(total);
  bannerFade_->setKeyValues(
      {{0.0, 1.0}, {static_cast<double>(bannerHoldMs_) / total, 1.0}, {1.0, 0.0}});
  bannerFade_->start();
}

void ArmCanvas::showStatusError() {
  if (!document_.statusIsError()) {
    lastStatusError_.clear();
    return;
  }
  const QString text = document_.statusMessage();
  // Said once: the first frame after a load repeats the load's message without its first line.
  const bool alreadySaid = !lastStatusError_.isEmpty() && lastStatusError_.contains(text);
  lastStatusError_ = text;
  if (!alreadySaid)
    showBanner(text);
}

}  // namespace redlab::gui
