#include "plots/plot_panel.h"

#include <QShowEvent>
#include <QTabWidget>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/canvas_style.h"
#include "plots/plot_style.h"
#include "redlab/methods/method_description.h"
#include "redlab/motion/series_decimation.h"

namespace redlab::gui {
namespace {

constexpr double kMillimetres = 1000.0;
// Point sizes chosen so that a plot stays legible on a projector at the back of a classroom.
constexpr int kPlotTickPoints = 13;
constexpr int kLegendFontPoints = 13;

// The canvas's Okabe-Ito colours (distinguishable with every common colour-vision
// deficiency) in the order the curves take them. Yellow comes last: on white it is the hardest
// to see.
const QColor& paletteColour(int index) {
  static const QColor* const colours[] = {&style::kBlue,   &style::kVermillion, &style::kGreen,
                                          &style::kPurple, &style::kOrange,     &style::kSkyBlue,
                                          &style::kBlack,  &style::kYellow};
  constexpr int count = static_cast<int>(sizeof(colours) / sizeof(colours[0]));
  return *colours[index % count];
}

const char* jointUnit(JointType type) {
  return type == JointType::Prismatic ? "m" : "rad";
}

// "m", "rad" or "m, rad": the units that occur among the joints, for an axis label.
QString jointUnits(const std::vector<JointType>& joints, const QString& perTime) {
  bool prismatic = false;
  bool revolute = false;
  for (JointType type : joints) {
    if (type == JointType::Prismatic)
      prismatic = true;
    else
      revolute = true;
  }
  QStringList units;
  if (prismatic)
    units << "m" + perTime;
  if (revolute)
    units << "rad" + perTime;
  return units.join(", ");
}

}  // namespace

bool PlotPanel::Layout::operator==(const Layout& other) const {
  return joints == other.joints && taskDimension == other.taskDimension &&
         trajectory == other.trajectory && ghosts == other.ghosts && cyclic == other.cyclic &&
         rateBounds == other.rateBounds;
}

PlotPanel::PlotPanel(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  tabs_ = new QTabWidget(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);

  const QString titles[kPlotCount] = {tr("Joint positions"), tr("Joint rates"), tr("Position"),
                                      tr("Velocity"), tr("Tracking error")};
  for (int i = 0; i < kPlotCount; ++i) {
    auto* plot = new QCustomPlot(tabs_);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // Panning a dense trajectory stays fluid; the still picture is antialiased again.
    plot->setNoAntialiasingOnDrag(true);
    // One polyline per graph instead of a segment per sample: with 20 joints x 600 samples
    // per live window this keeps a replot within a frame (tests/benchmarks/gui).
    plot->setPlottingHint(QCP::phFastPolylines, true);
    styleAxis(plot->xAxis, tr("Time t (s)"), kPlotTickPoints);
    styleAxis(plot->yAxis, QString(), kPlotTickPoints);
    keepFittedToHeight(plot);
    // The legend sits right of the axes so that it never hides a curve, at the top of a
    // column whose empty element below takes the spare height (else the entries spread out).
    plot->legend->setVisible(true);
    QFont legendFont = plot->legend->font();
    legendFont.setPointSize(kLegendFontPoints);
    plot->legend->setFont(legendFont);
    auto* legendColumn = new QCPLayoutGrid;
    plot->plotLayout()->addElement(0, 1, legendColumn);
    plot->plotLayout()->setColumnStretchFactor(1, 0.001);
    legendColumn->addElement(0, 0, plot->legend);
    legendColumn->addElement(1, 0, new QCPLayoutElement(plot));
    legendColumn->setRowStretchFactor(0, 0.001);
    legendColumn->setMargins(QMargins(0, 8, 8, 0));

    auto* line = new QCPItemStraightLine(plot);
    line->setPen(QPen(Qt::black, 2.0, Qt::DashDotLine));
    line->point1->setCoords(0.0, 0.0);
    line->point2->setCoords(0.0, 1.0);
    line->setVisible(false);

    plots_[i] = plot;
    cursorLines_[i] = line;
    tabs_->addTab(plot, titles[i]);

    // A zoom or pan of a planned run shows a time range the curves were not decimated for.
    connect(plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this, i](const QCPRange&) {
              if (settingTimeRange_ || !showsTrajectory())
                return;
              resample_[i] = true;
              scheduleReplot();
            });
    // The axis rect's width is known only once a replot has laid the plot out: a wider plot
    // (a resize, a legend hidden) needs more points, a much narrower one far fewer.
    connect(plot, &QCustomPlot::afterLayout, this, [this, i] {
      if (stale_[i] || !showsTrajectory())
        return;
      const int columns = pixelColumns(i);
      if (columns > decimatedColumns_[i] || 2 * columns < decimatedColumns_[i]) {
        resample_[i] = true;
        scheduleReplot();
      }
    });
  }

  // One single-shot timer coalesces every change (frames, cursor moves, edits) into at most
  // one replot per interval, whatever the rate of the document's signals.
  replotTimer_.setSingleShot(true);
  replotTimer_.setInterval(kReplotIntervalMs);
  connect(&replotTimer_, &QTimer::timeout, this, &PlotPanel::replotVisible);
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int) { scheduleReplot(); });

  connect(&document_, &SceneDocument::frameChanged, this, [this] {
    // In trajectory mode a frame only moves the cursor, which cursorChanged handles.
    if (!showsTrajectory())
      markAllStale();
    scheduleReplot();
  });
  connect(&document_, &SceneDocument::cursorChanged, this, [this](int) {
    updateCursorLines();
    scheduleReplot();
  });
  connect(&document_, &SceneDocument::trajectoryChanged, this, &PlotPanel::sceneOrModeChanged);
  connect(&document_, &SceneDocument::sceneChanged, this, &PlotPanel::sceneOrModeChanged);
  connect(&document_, &SceneDocument::modeChanged, this, [this](RunMode) { sceneOrModeChanged(); });
  // Variants added or removed change the set of graphs; rebuilt ghosts restart their curves.
  connect(&document_, &SceneDocument::comparisonChanged, this, &PlotPanel::sceneOrModeChanged);

  rebuildGraphs(currentLayout());
  refreshNow();
}

QCustomPlot* PlotPanel::plot(PlotKind kind) const {
  return plots_[static_cast<int>(kind)];
}

QCPItemStraightLine* PlotPanel::cursorLine(PlotKind kind) const {
  return cursorLines_[static_cast<int>(kind)];
}

void PlotPanel::showPlot(PlotKind kind) {
  tabs_->setCurrentIndex(static_cast<int>(kind));
}

PlotKind PlotPanel::shownPlot() const {
  // The tabs were added in PlotKind's order, one per plot.
  const int index = tabs_->currentIndex();
  return index >= 0 && index < kPlotCount ? static_cast<PlotKind>(index) : PlotKind::JointPositions;
}

void PlotPanel::refreshNow() {
  const Layout layout = currentLayout();
  if (!(layout == layout_))
    rebuildGraphs(layout);
  for (int i = 0; i < kPlotCount; ++i)
    updateData(i);
  updateCursorLines();
  replotTimer_.stop();
  plots_[tabs_->currentIndex()]->replot();
}

void PlotPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Each plot fits its titles and legend to its own height when it is laid out
  // (keepFittedToHeight()): the tabs may not have followed the panel's new size yet.
  scheduleReplot();
}

void PlotPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  // Changes that came while the panel was hidden were not drawn.
  scheduleReplot();
}

PlotPanel::Layout PlotPanel::currentLayout() const {
  Layout layout;
  for (const Joint& joint : document_.model().joints)
    layout.joints.push_back(joint.type);
  layout.taskDimension = taskDimension(document_.scenario().problem.space);
  layout.trajectory = showsTrajectory();
  for (const GhostArm& ghost : document_.ghosts())
    layout.ghosts.push_back(QString::fromStdString(ghost.label));
  layout.cyclic = layout.trajectory && document_.scenario().plan.path.type != PathType::Line;
  const ResolverSettings& settings = document_.scenario().problem.settings;
  if (methodInfo(settings.method).reads(ParameterField::RateBounds))
    layout.rateBounds.assign(settings.rateBounds.data(),
                             settings.rateBounds.data() + settings.rateBounds.size());
  return layout;
}

void PlotPanel::rebuildGraphs(const Layout& layout) {
  layout_ = layout;
  const bool orientation = layout.taskDimension >= 3;
  const int joints = static_cast<int>(layout.joints.size());

  auto addGraph = [this](PlotKind kind, PlotSeries series, const QString& name, int colour,
                         Qt::PenStyle style = Qt::SolidLine) {
    const int index = static_cast<int>(kind);
    QCPGraph* graph = plots_[index]->addGraph();
    graph->setName(name);
    graph->setPen(QPen(paletteColour(colour), kCurvePenWidth, style));
    series_[index].push_back(series);
  };

  for (int i = 0; i < kPlotCount; ++i) {
    plots_[i]->clearGraphs();
    series_[i].clear();
  }

  for (int j = 0; j < joints; ++j) {
    const QString unit = jointUnit(layout.joints[j]);
    addGraph(PlotKind::JointPositions, {PlotQuantity::JointPosition, j},
             QString("q%1 (%2)").arg(j + 1).arg(unit), j);
    // dq/dt rather than a combining dot above q, which many fonts drop.
    addGraph(PlotKind::JointRates, {PlotQuantity::JointRate, j},
             QString("dq%1/dt (%2/s)").arg(j + 1).arg(unit), j);
  }
  if (layout.cyclic)
    // On a closed path it touches 0 at every cycle's end when the method is repeatable; what
    // it touches instead is the drift of that cycle (Klein and Huang).
    addGraph(PlotKind::JointPositions, {PlotQuantity::JointDrift, 0}, tr("|q − q₁| drift"), joints,
             Qt::DashDotLine);
  setAxisTitle(plot(PlotKind::JointPositions)->yAxis,
               tr("q (%1)").arg(jointUnits(layout.joints, "")));
  addRateBoundGraphs(layout);
  setAxisTitle(plot(PlotKind::JointRates)->yAxis,
               tr("dq/dt (%1)").arg(jointUnits(layout.joints, "/s")));

  const QString coordinates[3] = {"x", "y", "\u03c6"};
  // x-dot and y-dot exist precomposed; phi-dot would need the combining dot (see above).
  const QString rates[3] = {"\u1e8b", "\u1e8f", "d\u03c6/dt"};
  for (int r = 0; r < layout.taskDimension && r < 3; ++r) {
    const bool angle = r == 2;
    addGraph(PlotKind::Position, {PlotQuantity::Position, r},
             QString("%1 (%2)").arg(coordinates[r], angle ? "rad" : "m"), r);
    addGraph(PlotKind::Velocity, {PlotQuantity::AchievedVelocity, r},
             QString("%1 (%2)").arg(rates[r], angle ? "rad/s" : "m/s"), r);
  }
  if (layout.trajectory) {
    // Planned beside achieved in the same colour, dashed: a gap between them is the method's
    // error (or a clamped rate), visible at a glance.
    for (int r = 0; r < layout.taskDimension && r < 3; ++r)
      addGraph(PlotKind::Velocity, {PlotQuantity::PlannedVelocity, r},
               QString("%1 planned (%2)").arg(rates[r], r == 2 ? "rad/s" : "m/s"), r, Qt::DashLine);
  }
  setAxisTitle(plot(PlotKind::Position)->yAxis, orientation ? tr("x (m), φ (rad)") : tr("x (m)"));
  setAxisTitle(plot(PlotKind::Velocity)->yAxis, orientation ? tr("ẋ (m/s, rad/s)") : tr("ẋ (m/s)"));

  if (layout.trajectory) {
    addGraph(PlotKind::TrackingError, {PlotQuantity::PathDeviation, 0, kMillimetres},
             tr("path deviation (mm)"), 0);
    addGraph(PlotKind::TrackingError, {PlotQuantity::VelocityError, 0, kMillimetres},
             tr("|\u1e8b \u2212 \u1e8b planned| (mm/s)"), 1);
    setAxisTitle(plot(PlotKind::TrackingError)->yAxis, tr("mm, mm/s"));
  } else {
    addGraph(PlotKind::TrackingError, {PlotQuantity::DistanceToTarget, 0, kMillimetres},
             tr("|x\u1d48 \u2212 x| to the target (mm)"), 0);
    setAxisTitle(plot(PlotKind::TrackingError)->yAxis, tr("error (mm)"));
  }
  addGhostGraphs(layout.ghosts);
  markAllStale();
}

void PlotPanel::addRateBoundGraphs(const Layout& layout) {
  const std::vector<double>& bounds = layout.rateBounds;
  if (bounds.empty())
    return;
  QCustomPlot* rates = plot(PlotKind::JointRates);
  auto& series = series_[static_cast<int>(PlotKind::JointRates)];
  // One bound for every joint (the usual case) is one pair of grey lines; else each joint's
  // pair in its colour.
  const bool shared = std::all_of(bounds.begin(), bounds.end(),
                                  [&](double bound) { return bound == bounds.front(); });
  const int pairs = shared ? 1 : static_cast<int>(bounds.size());
  for (int j = 0; j < pairs; ++j) {
    const QColor colour = shared ? QColor(90, 90, 90) : paletteColour(j);
    for (double sign : {1.0, -1.0}) {
      QCPGraph* graph = rates->addGraph();
      graph->setPen(QPen(colour, 1.5, Qt::DotLine));
      PlotSeries level{PlotQuantity::Level, j};
      level.level = sign * bounds[j];
      series.push_back(level);
      if (j == 0 && sign > 0.0)
        graph->setName(shared ? tr("± rate bound (sns)") : tr("± rate bounds (sns)"));
      else
        graph->removeFromLegend();
    }
  }
}

void PlotPanel::addGhostGraphs(const std::vector<QString>& labels) {
  for (int i = 0; i < kPlotCount; ++i) {
    QCustomPlot* plot = plots_[i];
    const int ownGraphs = static_cast<int>(series_[i].size());
    for (int ghost = 0; ghost < static_cast<int>(labels.size()); ++ghost) {
      // The canvas's colour and dash of this ghost, so that arm and curves read as one.
      const QPen pen(style::ghostColour(ghost), kCurvePenWidth, style::ghostLine(ghost));
      bool named = false;
      for (int g = 0; g < ownGraphs; ++g) {
        PlotSeries series = series_[i][g];
        // A ghost's planned rate (Eq. 2.69, from its own x) is left out: in the ghost's dash it
        // would look like its achieved rate, and the error plot shows the gap between the two.
        if (series.quantity == PlotQuantity::PlannedVelocity ||
            series.quantity == PlotQuantity::Level)
          continue;
        series.ghost = ghost;
        QCPGraph* graph = plot->addGraph();
        graph->setPen(pen);
        // One legend entry per ghost, whatever the number of joints: its curves sit beside
        // the scene's own of the same quantity, which the scene's entries name.
        if (!named) {
          graph->setName(labels[ghost]);
          named = true;
        } else {
          graph->setName(labels[ghost] + ": " + plot->graph(g)->name());
          graph->removeFromLegend();
        }
        series_[i].push_back(series);
      }
    }
  }
}

void PlotPanel::sceneOrModeChanged() {
  const Layout layout = currentLayout();
  if (!(layout == layout_))
    rebuildGraphs(layout);
  markAllStale();
  updateCursorLines();
  scheduleReplot();
}

void PlotPanel::markAllStale() {
  stale_.fill(true);
}

void PlotPanel::scheduleReplot() {
  if (!replotTimer_.isActive())
    replotTimer_.start();
}

void PlotPanel::replotVisible() {
  // A hidden panel (a closed dock) draws nothing; showEvent catches up.
  if (!isVisible())
    return;
  const int index = tabs_->currentIndex();
  if (stale_[index])
    updateData(index);
  else if (resample_[index] && showsTrajectory())
    resampleTrajectoryData(index);
  plots_[index]->replot();
}

bool PlotPanel::showsTrajectory() const {
  return document_.mode() == RunMode::Trajectory && document_.trajectory().has_value();
}

void PlotPanel::updateData(int index) {
  if (showsTrajectory())
    updateTrajectoryData(index);
  else
    updateLiveData(index);
  stale_[index] = false;
}

double PlotPanel::cursorValue(PlotKind kind, int graph) const {
  const int index = static_cast<int>(kind);
  if (!showsTrajectory() || graph < 0 || graph >= static_cast<int>(series_[index].size()))
    return std::numeric_limits<double>::quiet_NaN();
  const PlotSeries& series = series_[index][graph];
  const TrajectoryHistory* run = runOf(series);
  // A ghost's run shares the plan's time grid; one that stopped early has no sample here.
  const int cursor = std::max(document_.cursor(), 0);
  if (run == nullptr || cursor >= run->steps())
    return std::numeric_limits<double>::quiet_NaN();
  return seriesValue(series, *run, cursor);
}

const TrajectoryHistory* PlotPanel::runOf(const PlotSeries& series) const {
  if (!showsTrajectory())
    return nullptr;
  if (series.ghost < 0)
    return &document_.trajectory()->history;
  // A ghost whose method could not run at all has no run, and so no curve.
  const std::vector<GhostArm>& ghosts = document_.ghosts();
  return series.ghost < static_cast<int>(ghosts.size()) && ghosts[series.ghost].run
             ? &ghosts[series.ghost].run->history
             : nullptr;
}

int PlotPanel::pixelColumns(int index) const {
  const QCustomPlot* plot = plots_[index];
  // Before its first replot a plot's axis rect has no width yet: the widget's is an upper bound.
  const int logical = plot->axisRect()->width() > 0 ? plot->axisRect()->width() : plot->width();
  // Too few columns would show a coarse curve until the first layout corrects them.
  constexpr int kFewestColumns = 200;
  return std::max(kFewestColumns, static_cast<int>(std::ceil(logical * plot->devicePixelRatioF())));
}

void PlotPanel::setTimeRange(int index, double lower, double upper) {
  settingTimeRange_ = true;
  plots_[index]->xAxis->setRange(lower, upper);
  settingTimeRange_ = false;
}

namespace {

// Fills `graph` with the finite points (time(k), value(k)) for k = 0 ... count - 1: a NaN
// from a failed step or a missing entry would otherwise break the line or the axis range.
template <typename Time, typename Value>
void fillGraph(QCPGraph* graph, int count, Time time, Value value) {
  QVector<double> keys;
  QVector<double> values;
  keys.reserve(count);
  values.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double t = time(k);
    const double v = value(k);
    if (std::isfinite(t) && std::isfinite(v)) {
      keys.push_back(t);
      values.push_back(v);
    }
  }
  graph->setData(keys, values, true);
}

// Fits the value axis to the curves with a margin, so that no curve runs along the frame.
void fitValueAxis(QCustomPlot* plot) {
  plot->yAxis->rescale(true);
  QCPRange range = plot->yAxis->range();
  const double margin = std::max(0.05 * range.size(), 1e-6);
  plot->yAxis->setRange(range.lower - margin, range.upper + margin);
}

}  // namespace

void PlotPanel::updateLiveData(int index) {
  const LiveTrace& trace = document_.trace();
  const std::vector<GhostArm>& ghosts = document_.ghosts();
  QCustomPlot* plot = plots_[index];
  const std::vector<PlotSeries>& series = series_[index];
  for (int g = 0; g < static_cast<int>(series.size()); ++g) {
    const PlotSeries& s = series[g];
    const LiveTrace* source = &trace;
    if (s.ghost >= 0)
      source = s.ghost < static_cast<int>(ghosts.size()) ? &ghosts[s.ghost].trace : nullptr;
    const int samples = source ? static_cast<int>(source->size()) : 0;
    fillGraph(
        plot->graph(g), samples, [&](int k) { return (*source)[k].time; },
        [&](int k) { return seriesValue(s, (*source)[k]); });
  }
  const int count = static_cast<int>(trace.size());
  // The live view scrolls: the newest kTraceSeconds, starting at 0 until that much has run.
  // While the loop runs this overrides a zoom; paused, the user can zoom and pan freely.
  const double newest = count > 0 ? trace.back().time : 0.0;
  const double upper = std::max(newest, SceneDocument::kTraceSeconds);
  plot->xAxis->setRange(upper - SceneDocument::kTraceSeconds, upper);
  if (count > 0)
    fitValueAxis(plot);
}

void PlotPanel::updateTrajectoryData(int index) {
  const TrajectoryHistory& history = document_.trajectory()->history;
  const int count = history.steps();
  if (count > 0)
    setTimeRange(index, history.time(0), history.time(count - 1));
  resampleTrajectoryData(index);
  fitValueAxis(plots_[index]);
}

void PlotPanel::resampleTrajectoryData(int index, int columns) {
  QCustomPlot* plot = plots_[index];
  if (columns <= 0)
    columns = pixelColumns(index);
  const QCPRange shown = plot->xAxis->range();
  // Zoomed in, the curves are decimated over three times the shown range, so that a pan by up
  // to a plot's width still has curves to show before the next replot decimates again.
  const double span = shown.size();
  const PixelColumns window{shown.lower - span, shown.upper + span, 3 * columns};
  // The graphs of one run (the scene's, or a ghost's) are decimated in one pass over its
  // history, which at 10^6 steps is read from memory once rather than once per curve.
  const std::vector<PlotSeries>& series = series_[index];
  std::vector<bool> done(series.size(), false);
  for (int first = 0; first < static_cast<int>(series.size()); ++first) {
    if (done[first])
      continue;
    const TrajectoryHistory* source = runOf(series[first]);
    std::vector<int> graphs;
    for (int g = first; g < static_cast<int>(series.size()); ++g) {
      if (!done[g] && runOf(series[g]) == source) {
        graphs.push_back(g);
        done[g] = true;
      }
    }
    const int samples = source ? source->steps() : 0;
    const std::vector<DecimatedSeries> curves = decimateSeriesSharingKeys(
        samples, static_cast<int>(graphs.size()), [&](int k) { return source->time(k); },
        [&](int k, double* values) {
          for (std::size_t i = 0; i < graphs.size(); ++i)
            values[i] = seriesValue(series[graphs[i]], *source, k);
        },
        window);
    for (std::size_t i = 0; i < graphs.size(); ++i) {
      const DecimatedSeries& points = curves[i];
      QVector<QCPGraphData> data(points.size());
      for (int k = 0; k < points.size(); ++k)
        data[k] = QCPGraphData(points.keys[k], points.values[k]);
      plot->graph(graphs[i])->data()->set(data, true);
    }
  }
  decimatedColumns_[index] = columns;
  resample_[index] = false;
}

void PlotPanel::updateCursorLines() {
  const bool visible = showsTrajectory();
  double time = 0.0;
  if (visible) {
    const TrajectoryHistory& history = document_.trajectory()->history;
    const int cursor = std::clamp(document_.cursor(), 0, history.steps() - 1);
    time = history.time(cursor);
  }
  for (QCPItemStraightLine* line : cursorLines_) {
    line->setVisible(visible);
    line->point1->setCoords(time, 0.0);
    line->point2->setCoords(time, 1.0);
  }
}

}  // namespace redlab::gui
