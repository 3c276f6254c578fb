#include "plots/plot_style.h"

#include <QFontMetrics>
#include <QRegularExpression>

#include <qcustomplot.h>

#include <algorithm>

namespace redlab::gui {
namespace {

// The title an axis was given, kept beside the one it shows (which may be shorter).
constexpr const char* kFullTitle = "redlabFullTitle";
// The title's point size styleAxis() chose, from which a fit starts.
constexpr const char* kAxisTitlePointsProperty = "redlabTitlePoints";

int titlePoints(const QCPAxis* axis) {
  const QVariant points = axis->property(kAxisTitlePointsProperty);
  return points.isValid() ? points.toInt() : axis->labelFont().pointSize();
}

// Shows `title` at `points`; returns whether that changed the axis.
bool showTitle(QCPAxis* axis, const QString& title, int points) {
  QFont font = axis->labelFont();
  const bool changed = axis->label() != title || font.pointSize() != points;
  if (font.pointSize() != points) {
    font.setPointSize(points);
    axis->setLabelFont(font);
  }
  if (axis->label() != title)
    axis->setLabel(title);
  return changed;
}

// The largest size from the styled one down to kSmallestTitlePoints at which `title` is at most
// `length` px long, or 0 if there is none.
int pointsToFit(const QCPAxis* axis, const QString& title, int length) {
  QFont font = axis->labelFont();
  for (int points = titlePoints(axis); points >= kSmallestTitlePoints; --points) {
    font.setPointSize(points);
    if (QFontMetrics(font).horizontalAdvance(title) <= length)
      return points;
  }
  return 0;
}

// The value axis's title along an axis `length` px long: whole, smaller, without units, or none.
bool fitAlong(QCPAxis* axis, int length) {
  const QString full = axisTitle(axis);
  for (const QString& title : {full, withoutUnits(full)})
    if (const int points = pointsToFit(axis, title, length); points > 0)
      return showTitle(axis, title, points);
  return showTitle(axis, QString(), titlePoints(axis));
}

}  // namespace

void styleAxis(QCPAxis* axis, const QString& title, int tickPoints) {
  QFont ticks = axis->tickLabelFont();
  ticks.setPointSize(tickPoints);
  axis->setTickLabelFont(ticks);
  QFont font = axis->labelFont();
  font.setPointSize(tickPoints + 1);
  axis->setLabelFont(font);
  axis->setProperty(kAxisTitlePointsProperty, tickPoints + 1);
  setAxisTitle(axis, title);
}

void setAxisTitle(QCPAxis* axis, const QString& title) {
  axis->setProperty(kFullTitle, title);
  axis->setLabel(title);
}

QString axisTitle(const QCPAxis* axis) {
  const QVariant title = axis->property(kFullTitle);
  return title.isValid() ? title.toString() : axis->label();
}

QString withoutUnits(const QString& title) {
  static const QRegularExpression units(QStringLiteral("\\s*\\([^()]*\\)"));
  return QString(title).remove(units).trimmed();
}

bool fitPlotToHeight(QCustomPlot* plot, int height) {
  bool changed = false;
  // A strip of 70 lines under a 700-line projector's canvas (F5) had five overlapping tick
  // labels and a legend cut off at its second entry.
  const int ticks = std::clamp(height / 50, 2, 5);
  if (plot->yAxis->ticker()->tickCount() != ticks) {
    plot->yAxis->ticker()->setTickCount(ticks);
    changed = true;
  }
  // The time axis's unit is the one every tab shares: its title is the first to go.
  const QString time = height < kTimeTitleHeight ? QString() : axisTitle(plot->xAxis);
  if (plot->xAxis->label() != time) {
    plot->xAxis->setLabel(time);
    changed = true;
  }
  const bool legend = height >= plot->legend->minimumOuterSizeHint().height() + 16;
  if (plot->legend->visible() != legend) {
    plot->legend->setVisible(legend);
    changed = true;
  }
  // The value axis runs the axis rect's height: the plot's less its margins, as last laid out
  // (before the first layout, a guess that errs short).
  const QCPAxisRect* rect = plot->axisRect();
  const int margins = rect->rect().height() > 0 ? rect->outerRect().height() - rect->height() : 60;
  return fitAlong(plot->yAxis, height - margins) || changed;
}

void keepFittedToHeight(QCustomPlot* plot) {
  QObject::connect(plot, &QCustomPlot::afterLayout, plot, [plot] {
    if (fitPlotToHeight(plot, plot->viewport().height()))
      plot->replot(QCustomPlot::rpQueuedReplot);
  });
}

}  // namespace redlab::gui
