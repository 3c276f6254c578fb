#include "panels/svd_panel.h"

#include <QFont>
#include <QLabel>
#include <QScrollArea>
#include <QShowEvent>
#include <QTextDocument>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/plot_style.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/kinematics/manipulability.h"
#include "redlab/methods/jacobian_insight.h"
#include "redlab/methods/method_description.h"
#include "redlab/motion/series_decimation.h"
#include "redlab/text/number_format.h"

namespace redlab::gui {
namespace {

// Point sizes for a side panel that still reads on a projector.
constexpr int kSvdTickPoints = 11;
constexpr int kNumberFontPoints = 12;
constexpr int kNoteFontPoints = 10;
constexpr int kGainPlotHeight = 280;
constexpr int kDeterminantPlotHeight = 200;
constexpr double kMarkerSize = 11.0;
// Rates mode has no clock; its record keeps this many postures instead of seconds.
constexpr int kRatesRecordLength = 600;

// Okabe-Ito colours, as in the plot panel: distinguishable with colour-vision deficiencies.
const QColor kBlue(0x00, 0x72, 0xB2);
const QColor kVermillion(0xD5, 0x5E, 0x00);
const QColor kGreen(0x00, 0x9E, 0x73);

QString number(double value) {
  if (std::isnan(value))
    return QStringLiteral("—");
  if (std::isinf(value))
    return QStringLiteral("∞");
  return QString::fromStdString(formatFixed(value));
}

QCPGraph* addCurve(QCustomPlot* plot, const QColor& colour, Qt::PenStyle style,
                   const QString& name) {
  QCPGraph* graph = plot->addGraph();
  graph->setPen(QPen(colour, kCurvePenWidth, style));
  graph->setName(name);
  return graph;
}

QCPGraph* addMarks(QCustomPlot* plot, const QColor& colour, QCPScatterStyle::ScatterShape shape) {
  QCPGraph* graph = plot->addGraph();
  graph->setLineStyle(QCPGraph::lsNone);
  graph->setScatterStyle(QCPScatterStyle(shape, QPen(Qt::black, 1.5), QBrush(colour), kMarkerSize));
  graph->removeFromLegend();
  return graph;
}

// The unit of sigma_i: J_e maps joint rates (m/s or rad/s) to task rates (m/s, rad/s), so
// its singular values carry a unit only when every column and row share one.
QString sigmaUnit(const ArmModel& model, TaskSpace space) {
  if (space != TaskSpace::Position)
    return {};
  const int revolute = model.revoluteCount();
  if (revolute == model.dof())
    return QStringLiteral("m/rad");
  if (revolute == 0)
    return QStringLiteral("m/m");
  return {};
}

}  // namespace

SvdPanel::SvdPanel(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  // The content scrolls rather than squeezing the plots when the dock is short.
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  outer->addWidget(scroll);
  auto* content = new QWidget;
  scroll->setWidget(content);
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(6, 6, 6, 6);

  auto makeLabel = [content, layout](int points) {
    auto* label = new QLabel(content);
    QFont font = label->font();
    font.setPointSize(points);
    label->setFont(font);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(label);
    return label;
  };
  verdict_ = makeLabel(kNumberFontPoints);
  numbers_ = makeLabel(kNumberFontPoints);
  note_ = makeLabel(kNoteFontPoints);

  gainPlot_ = new QCustomPlot(content);
  gainPlot_->setMinimumHeight(kGainPlotHeight);
  styleAxis(gainPlot_->xAxis, tr("Singular value σ"), kSvdTickPoints);
  styleAxis(gainPlot_->yAxis, tr("Gain (Eq. 2.48)"), kSvdTickPoints);
  exactCurve_ = addCurve(gainPlot_, kBlue, Qt::DashLine, tr("1/σ (pseudo-inverse)"));
  dampedCurve_ = addCurve(gainPlot_, kVermillion, Qt::SolidLine, tr("σ/(σ²+λ²) (damped)"));
  exactMarks_ = addMarks(gainPlot_, kBlue, QCPScatterStyle::ssCircle);
  dampedMarks_ = addMarks(gainPlot_, kVermillion, QCPScatterStyle::ssDiamond);
  gainPlot_->legend->setVisible(true);
  QFont legendFont = gainPlot_->legend->font();
  legendFont.setPointSize(kSvdTickPoints);
  gainPlot_->legend->setFont(legendFont);
  // Top right stays empty: 1/sigma falls to the right and the damped curve peaks at lambda.
  gainPlot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  layout->addWidget(gainPlot_, 3);

  determinantPlot_ = new QCustomPlot(content);
  determinantPlot_->setMinimumHeight(kDeterminantPlotHeight);
  styleAxis(determinantPlot_->yAxis, tr("det(J_a)"), kSvdTickPoints);
  determinantCurve_ = addCurve(determinantPlot_, kGreen, Qt::SolidLine, tr("det(J_a)"));
  // The zero line is what the reader looks for: a crossing is an algorithmic singularity.
  auto* zero = new QCPItemStraightLine(determinantPlot_);
  zero->setPen(QPen(Qt::black, 1.0, Qt::DotLine));
  zero->point1->setCoords(0.0, 0.0);
  zero->point2->setCoords(1.0, 0.0);
  cursorLine_ = new QCPItemStraightLine(determinantPlot_);
  cursorLine_->setPen(QPen(Qt::black, 2.0, Qt::DashDotLine));
  cursorLine_->point1->setCoords(0.0, 0.0);
  cursorLine_->point2->setCoords(0.0, 1.0);
  cursorLine_->setVisible(false);
  layout->addWidget(determinantPlot_, 2);
  layout->addStretch(1);

  refreshTimer_.setSingleShot(true);
  refreshTimer_.setInterval(kRefreshIntervalMs);
  connect(&refreshTimer_, &QTimer::timeout, this, &SvdPanel::refresh);

  connect(&document_, &SceneDocument::frameChanged, this, [this] {
    recordDeterminant();
    scheduleRefresh();
  });
  connect(&document_, &SceneDocument::cursorChanged, this, [this](int) { scheduleRefresh(); });
  auto restart = [this] {
    liveDeterminants_.clear();
    lastRecordedPosture_.resize(0);
    ratesCount_ = 0;
    runDeterminantsStale_ = true;
    recordDeterminant();
    scheduleRefresh();
  };
  connect(&document_, &SceneDocument::sceneChanged, this, restart);
  connect(&document_, &SceneDocument::modeChanged, this, [restart](RunMode) { restart(); });
  connect(&document_, &SceneDocument::trajectoryChanged, this, [this] {
    runDeterminantsStale_ = true;
    scheduleRefresh();
  });

  recordDeterminant();
  refresh();
}

bool SvdPanel::showsSingularity() const {
  const int full = static_cast<int>(std::min(analysis_.u.rows(), analysis_.v.rows()));
  return analysis_.rank < full;
}

QString SvdPanel::summaryText() const {
  QTextDocument text;
  QStringList lines;
  for (const QLabel* label : {verdict_, numbers_, note_}) {
    text.setHtml(label->text());
    lines << text.toPlainText();
  }
  return lines.join('\n');
}

void SvdPanel::refreshNow() {
  refreshTimer_.stop();
  refresh();
}

void SvdPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  refreshNow();
}

void SvdPanel::scheduleRefresh() {
  // A hidden panel catches up in showEvent; while running it would only cost frame time.
  if (isVisible() && !refreshTimer_.isActive())
    refreshTimer_.start();
}

bool SvdPanel::augmented() const {
  return methodInfo(document_.settings().method).needsRedundancyRows;
}

void SvdPanel::refresh() {
  const Eigen::MatrixXd jacobian = endEffectorJacobian(document_.model(), document_.posture(),
                                                       document_.scenario().problem.space);
  analysis_ = analyzeJacobian(jacobian, document_.settings().rankTolerance);
  manipulability_ = redlab::manipulability(jacobian);
  updateLabels();
  updateGainPlot();
  updateDeterminantPlot();
}

void SvdPanel::updateLabels() {
  const Eigen::VectorXd& sigma = analysis_.singularValues;
  const int full = static_cast<int>(sigma.size());
  const QString unit = sigmaUnit(document_.model(), document_.scenario().problem.space);

  verdict_->setText(showsSingularity()
                        ? tr("<b style='color:#D55E00'>Singular: rank %1 &lt; %2</b>, J_e has "
                             "lost a direction and 1/σ<sub>min</sub> is unbounded.")
                              .arg(analysis_.rank)
                              .arg(full)
                        : tr("<b>Regular posture</b>: J_e has full rank %1.").arg(full));

  // One row per number: name, value right-aligned, unit.
  QString rows;
  auto row = [&rows](const QString& name, double value, const QString& rowUnit) {
    rows += QString("<tr><td>%1&nbsp;</td><td align='right'>%2</td><td>&nbsp;%3</td></tr>")
                .arg(name, number(value), rowUnit);
  };
  for (int i = 0; i < full; ++i)
    row(QString("σ<sub>%1</sub>").arg(i + 1), sigma[i], unit);
  row(tr("κ = σ<sub>max</sub>/σ<sub>min</sub>"), analysis_.conditionNumber, tr("(no unit)"));
  row(tr("w = √det(J<sub>e</sub>J<sub>e</sub><sup>T</sup>)"), manipulability_,
      unit.isEmpty() ? QString() : QString("(%1)<sup>%2</sup>").arg(unit).arg(full));
  const ResolverSettings& settings = document_.settings();
  row(tr("λ (Eq. 2.48)"), insightLambda(settings), QString());
  if (augmented()) {
    const double det = augmentedDeterminant(document_.scenario().problem, document_.posture(),
                                            document_.obstacles());
    row(tr("det(J<sub>a</sub>) (Eq. 2.35)"), det, QString());
  }
  numbers_->setText("<table cellspacing='1'>" + rows + "</table>");

  QStringList notes;
  notes << tr("σ<sub>i</sub>: SVD of J<sub>e</sub> (Eq. 2.17).");
  if (unit.isEmpty())
    notes << tr(
        "J<sub>e</sub> mixes m/m and m/rad columns (or m and rad rows), so σ and w "
        "carry mixed units.");
  const QString method = methodInfo(settings.method).title;
  notes << (methodUsesLambda(settings)
                ? tr("λ is the damping of %1.").arg(method)
                : tr("%1 does not damp; λ is damped least squares' setting, for comparison.")
                      .arg(method));
  if (augmented())
    notes << tr(
        "det(J<sub>a</sub>) = 0 at every singularity of J<sub>a</sub>; with J<sub>e</sub> "
        "of full rank it is algorithmic (Sec. 2.2.1.2).");
  note_->setText("<i>" + notes.join(" ") + "</i>");
}

void SvdPanel::updateGainPlot() {
  const double lambda = insightLambda(document_.settings());
  const Eigen::VectorXd& sigma = analysis_.singularValues;
  const GainPlotRange range = gainPlotRange(sigma, lambda);
  const SingularValueCurves curves =
      sampleSingularValueMaps(range.sigmaMax, lambda, range.gainMax, kCurveSamples);
  const QVector<double> keys(curves.sigma.begin(), curves.sigma.end());
  exactCurve_->setData(keys, QVector<double>(curves.exact.begin(), curves.exact.end()), true);
  dampedCurve_->setData(keys, QVector<double>(curves.damped.begin(), curves.damped.end()), true);
  dampedCurve_->setName(tr("σ/(σ²+λ²), λ = %1").arg(number(lambda)));

  // Marks beyond the top of the plot are drawn on its edge, so that a sigma near zero is
  // still seen; its value is in the labels above.
  QVector<double> marksKey, exactValue, dampedValue;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const SingularValueMap map = singularValueMap(sigma[i], lambda);
    marksKey << sigma[i];
    exactValue << std::min(map.exact, range.gainMax);
    dampedValue << map.damped;
  }
  exactMarks_->setData(marksKey, exactValue);
  dampedMarks_->setData(marksKey, dampedValue);
  gainPlot_->xAxis->setRange(0.0, range.sigmaMax);
  gainPlot_->yAxis->setRange(0.0, range.gainMax);
  gainPlot_->replot(QCustomPlot::rpQueuedReplot);
}

void SvdPanel::recordDeterminant() {
  if (!augmented() || document_.mode() == RunMode::Trajectory)
    return;
  const Eigen::VectorXd& q = document_.posture();
  double key = 0.0;
  if (document_.mode() == RunMode::Live) {
    key = document_.liveTime();
    if (!liveDeterminants_.empty() && key <= liveDeterminants_.back().key)
      return;  // The same frame signalled twice (e.g. an edit and a redraw).
    while (!liveDeterminants_.empty() &&
           liveDeterminants_.front().key < key - SceneDocument::kTraceSeconds)
      liveDeterminants_.pop_front();
  } else {
    // Rates mode: the arm only moves when posed by hand, so record each new posture.
    if (lastRecordedPosture_.size() == q.size() && lastRecordedPosture_ == q)
      return;
    key = ratesCount_++;
    if (static_cast<int>(liveDeterminants_.size()) >= kRatesRecordLength)
      liveDeterminants_.pop_front();
  }
  lastRecordedPosture_ = q;
  liveDeterminants_.push_back(
      {key, augmentedDeterminant(document_.scenario().problem, q, document_.obstacles())});
}

void SvdPanel::updateDeterminantPlot() {
  const bool show = augmented();
  determinantPlot_->setVisible(show);
  if (!show)
    return;

  const RedundancyProblem& problem = document_.scenario().problem;
  QVector<double> keys, values;
  const bool trajectory = document_.mode() == RunMode::Trajectory && document_.trajectory();
  if (trajectory) {
    const TrajectoryHistory& history = document_.trajectory()->history;
    if (runDeterminantsStale_) {
      // Each det(J_a) is a resolver call, too slow for every step of a run of 10^6. The curve
      // is only drawn, so a long run takes evenly spaced postures, kDeterminantsPerPixel per
      // pixel of the plot (with a floor for a plot not yet laid out): every k-th step, so an
      // extreme between two of them is not guaranteed to be drawn (a zero crossing narrower than
      // k steps can be missed). A run of fewer steps is computed at every one.
      const int pixels = std::max(determinantPlot_->width(), 400);
      runDeterminantColumns_ = evenlySpacedIndices(history.steps(), kDeterminantsPerPixel * pixels);
      runDeterminants_ = augmentedDeterminants(problem, history.q(), runDeterminantColumns_,
                                               document_.obstacles());
      runDeterminantsStale_ = false;
    }
    keys.reserve(static_cast<int>(runDeterminantColumns_.size()));
    for (int k : runDeterminantColumns_)
      keys << history.time(k);
    values = QVector<double>(runDeterminants_.begin(), runDeterminants_.end());
    const int cursor = std::clamp(document_.cursor(), 0, std::max(0, history.steps() - 1));
    const double t = history.steps() > 0 ? history.time(cursor) : 0.0;
    cursorLine_->point1->setCoords(t, 0.0);
    cursorLine_->point2->setCoords(t, 1.0);
  } else {
    for (const DeterminantSample& sample : liveDeterminants_) {
      keys << sample.key;
      values << sample.value;
    }
  }
  cursorLine_->setVisible(trajectory);
  styleAxis(
      determinantPlot_->xAxis,
      document_.mode() == RunMode::Rates ? tr("Posture number (rates mode)") : tr("Time t (s)"),
      kSvdTickPoints);
  determinantCurve_->setData(keys, values, true);
  determinantPlot_->rescaleAxes();
  // Keep zero in view: the distance from the zero line is the point of the plot.
  const QCPRange y = determinantPlot_->yAxis->range();
  const double low = std::min(y.lower, 0.0);
  const double high = std::max(y.upper, 0.0);
  const double pad = 0.1 * std::max(high - low, 1e-3);
  determinantPlot_->yAxis->setRange(low - pad, high + pad);
  if (keys.size() < 2)
    determinantPlot_->xAxis->setRange(keys.isEmpty() ? 0.0 : keys.front() - 1.0,
                                      keys.isEmpty() ? 1.0 : keys.front() + 1.0);
  determinantPlot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace redlab::gui
