#pragma once
/// \file
/// The application's style with half its horizontal padding in tabs, for a tab bar that must
/// show all its tabs on a 1280 px screen (the side panel's).

#include <QProxyStyle>

namespace redlab::gui {

class CompactTabStyle : public QProxyStyle {
 public:
  CompactTabStyle() : QProxyStyle(nullptr) {}

  int pixelMetric(PixelMetric metric, const QStyleOption* option = nullptr,
                  const QWidget* widget = nullptr) const override {
    const int base = QProxyStyle::pixelMetric(metric, option, widget);
    return metric == PM_TabBarTabHSpace ? base / 2 : base;
  }
};

}  // namespace redlab::gui
