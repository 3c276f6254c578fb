// PlotPanel, writing a plot to a file (File > Export plot): a slide's shape, a title line
// that names the scene, the method and the time, and no playhead where it would only thicken
// the value axis (t = 0). Apart from plot_panel.cpp, which draws the plots on screen.
#include <QDir>
#include <QFileInfo>
#include <QFontMetricsF>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "plots/plot_panel.h"
#include "plots/plot_style.h"
#include "redlab/methods/method_description.h"
#include "redlab/text/number_format.h"

namespace redlab::gui {
namespace {

// The title's point size before kExportScale: as large as the axis labels' on the slide.
constexpr int kTitlePoints = 15;
// The part of the width the title may fill: the legend's column takes the rest.
constexpr double kTitleShare = 0.75;
// Between the scene, the method and the time in the title.
const QString kTitleSeparator = QStringLiteral(" \u2013 ");

// Adds `title` as a row above the plot for the export; its destructor takes it away again,
// so the plot on screen never shows it.
class ExportTitle {
 public:
  // `width`: the plot's logical width. The title row shares the plot's first column (a
  // QCPLayoutGrid element spans one), so a title too wide for it breaks after the scene's
  // name, which is elided if it alone is still too wide.
  ExportTitle(QCustomPlot& plot, const QString& title, int width) : plot_(plot) {
    const QFont font(plot_.font().family(), kTitlePoints);
    const QFontMetricsF metrics(font);
    const double room = kTitleShare * width;
    QString text = title;
    const int split = title.indexOf(kTitleSeparator);
    if (metrics.horizontalAdvance(title) > room && split > 0)
      text = metrics.elidedText(title.left(split), Qt::ElideRight, room) + "\n" +
             title.mid(split + kTitleSeparator.size());
    plot_.plotLayout()->insertRow(0);
    element_ = new QCPTextElement(&plot_, text, font);
    element_->setTextColor(Qt::black);
    plot_.plotLayout()->addElement(0, 0, element_);
    // The legend's column spans no title row: the title row is one element wide.
    plot_.plotLayout()->setRowStretchFactor(0, 0.001);
  }
  ~ExportTitle() {
    plot_.plotLayout()->remove(element_);
    plot_.plotLayout()->simplify();
  }
  ExportTitle(const ExportTitle&) = delete;
  ExportTitle& operator=(const ExportTitle&) = delete;

 private:
  QCustomPlot& plot_;
  QCPTextElement* element_{nullptr};
};

}  // namespace

QString PlotPanel::exportTitle() const {
  const double time = showsTrajectory()
                          ? document_.trajectory()->history.time(std::clamp(
                                document_.cursor(), 0, document_.trajectory()->history.steps() - 1))
                          : document_.liveTime();
  const QString method =
      QString::fromLatin1(methodInfo(document_.scenario().problem.settings.method).key);
  const QString at = tr("t = %1 s").arg(QString::fromStdString(formatFixed(time, 2)));
  return QString::fromStdString(document_.scenario().title) + kTitleSeparator + method +
         kTitleSeparator + at;
}

QString PlotPanel::exportPlot(PlotKind kind, const QString& path) {
  const int index = static_cast<int>(kind);
  const QString shownPath = QDir::toNativeSeparators(path);
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != "png" && suffix != "pdf")
    return tr("Cannot export the plot to %1: the file name must end in .png or .pdf")
        .arg(shownPath);
  if (stale_[index])
    updateData(index);
  // The slide is wider than the plot on screen: its curves are decimated for the slide's width
  // (and again for the screen's after the export).
  if (showsTrajectory())
    resampleTrajectoryData(index, kExportWidth);
  updateCursorLines();
  QCustomPlot* plot = plots_[index];
  // At the start of the run the playhead lies on the value axis: on a slide it only makes the
  // axis look thick, and says nothing the title's t = 0 does not.
  QCPItemStraightLine* playhead = cursorLines_[index];
  const bool playheadShown = playhead->visible();
  if (playheadShown && playhead->point1->coords().x() <= plot->xAxis->range().lower)
    playhead->setVisible(false);
  // A slide's shape whatever the panel's (a strip under the canvas on screen): the plot is laid
  // out at the logical size and drawn kExportScale larger, fonts and lines with it.
  const int width = static_cast<int>(std::lround(kExportWidth / kExportScale));
  const int height = static_cast<int>(std::lround(kExportHeight / kExportScale));
  bool written = false;
  {
    const ExportTitle title(*plot, exportTitle(), width);
    fitPlotToHeight(plot, height);  // the slide has room for the legend and every tick
    written = suffix == "png" ? plot->savePng(path, width, height, kExportScale)
                              : plot->savePdf(path, width, height);
  }
  playhead->setVisible(playheadShown);
  fitPlotToHeight(plot, plot->height());
  plot->replot(QCustomPlot::rpQueuedReplot);
  if (showsTrajectory()) {
    resample_[index] = true;
    scheduleReplot();
  }
  if (!written)
    return tr("Could not write the plot to %1: check that the folder exists and is writable")
        .arg(shownPath);
  return {};
}

}  // namespace redlab::gui
