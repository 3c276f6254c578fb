#include "panels/run_controls.h"

#include <algorithm>
#include <initializer_list>

#include <QBoxLayout>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include "controls/number_field.h"
#include "redlab/text/number_format.h"

namespace redlab::gui {
namespace {

QToolButton* makeButton(QWidget* owner, QStyle::StandardPixmap icon, const QString& tip) {
  auto* button = new QToolButton;
  button->setIcon(owner->style()->standardIcon(icon));
  button->setToolTip(tip);
  button->setAutoRaise(true);
  button->setIconSize(QSize(24, 24));
  return button;
}

bool samePlan(const TrajectoryPlan& a, const TrajectoryPlan& b) {
  return a.period == b.period && a.intervals == b.intervals && a.deceleration == b.deceleration &&
         a.integrator == b.integrator;
}

const char* const kPlanTip = "Plan and run Sec. 2.3 from the current posture to the target";

}  // namespace

RunControls::RunControls(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  outer_ = new QVBoxLayout(this);
  outer_->setContentsMargins(6, 2, 6, 2);
  outer_->setSpacing(2);
  rows_ = new QBoxLayout(QBoxLayout::LeftToRight);
  rows_->setContentsMargins(0, 0, 0, 0);
  rows_->setSpacing(8);
  outer_->addLayout(rows_);
  transport_ = new QWidget;
  planFields_ = new QWidget;
  rows_->addWidget(transport_, 1);
  rows_->addWidget(planFields_);
  auto* layout = new QHBoxLayout(transport_);
  layout->setContentsMargins(0, 0, 0, 0);

  live_ = new QToolButton;
  live_->setText("Live");
  live_->setCheckable(true);
  live_->setToolTip("Live mode: the arm follows the target every frame (60 Hz)");
  trajectory_ = new QToolButton;
  trajectory_->setText("Trajectory");
  trajectory_->setCheckable(true);
  trajectory_->setToolTip("Trajectory mode: the planned run of Sec. 2.3 on a timeline");
  rates_ = new QToolButton;
  rates_->setText("Rates");
  rates_->setCheckable(true);
  rates_->setToolTip(
      "Velocity level (Examples 2.2-2.5): the arm stands still; drag the x-dot "
      "arrow and read the joint rates");
  // No exclusive QButtonGroup: it takes every unchecked button of the group out of the tab
  // order (Qt moves within a group by the arrows, which here step the run). The document's
  // mode checks exactly one of them instead (showMode()).
  for (QToolButton* button : {live_, trajectory_, rates_})
    layout->addWidget(button);
  layout->addSpacing(8);

  reset_ = makeButton(this, QStyle::SP_MediaSkipBackward, "Reset (Home)");
  back_ = makeButton(this, QStyle::SP_MediaSeekBackward, "Step back one Δt (Left)");
  play_ = makeButton(this, QStyle::SP_MediaPlay, "Play / pause (Space)");
  forward_ = makeButton(this, QStyle::SP_MediaSeekForward, "Step forward one Δt (Right)");
  for (QToolButton* button : {reset_, back_, play_, forward_})
    layout->addWidget(button);

  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setMinimumWidth(80);  // a 1024 px screen still fits the row beside the side panel
  timeline_->setToolTip("Timeline of the planned run: drag to scrub");
  layout->addWidget(timeline_, 1);
  time_ = new QLabel;
  time_->setMinimumWidth(170);
  layout->addWidget(time_);

  auto* planLayout = new QHBoxLayout(planFields_);
  planLayout->setContentsMargins(0, 0, 0, 0);

  // The scenario format's ranges (scenario.h): what a file may say, the fields accept.
  period_ = new NumberField("T", atLeast(kMinPlanPeriod), "s");
  period_->setWidthInDigits(6);
  period_->setToolTip(
      QString("T: duration of the run (Sec. 2.3, step 1).\n%1").arg(period_->rangeMessage()));
  intervals_ = new NumberField("N", wholeBetween(1, kMaxPlanIntervals));
  intervals_->setWidthInDigits(8);  // N = 10^7, the largest a file may say, has 8
  intervals_->setSingleStep(100);
  intervals_->setToolTip(
      QString("N: number of intervals, Δt = T/N.\n%1").arg(intervals_->rangeMessage()));
  deceleration_ = new NumberField("α", atLeast(0.0, /*open=*/true));
  deceleration_->setWidthInDigits(5);
  deceleration_->setSingleStep(0.5);
  deceleration_->setToolTip(QString("α of Eq. 2.69: the deceleration factor (the book uses 2 "
                                    "and 3; below 1 the run ends short).\n%1")
                                .arg(deceleration_->rangeMessage()));
  for (NumberField* field : {period_, intervals_, deceleration_})
    field->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  integrator_ = new QComboBox;
  integrator_->addItem("Euler (Eq. 2.71)", static_cast<int>(Integrator::Euler));
  integrator_->addItem("RK4", static_cast<int>(Integrator::RungeKutta4));
  planLayout->addWidget(new QLabel("T"));
  planLayout->addWidget(period_);
  planLayout->addWidget(new QLabel("N"));
  planLayout->addWidget(intervals_);
  planLayout->addWidget(new QLabel("α"));
  planLayout->addWidget(deceleration_);
  planLayout->addWidget(integrator_);
  plan_ = new QPushButton("Plan");
  plan_->setToolTip(kPlanTip);
  planLayout->addWidget(plan_);

  planLayout->addStretch(1);  // in its own row the fields stay together on the left

  message_ = new QLabel;
  message_->setObjectName("planMessage");
  message_->setWordWrap(true);
  message_->setStyleSheet("QLabel { color: #b03000; font-weight: bold; }");
  message_->hide();
  outer_->addWidget(message_);

  planningRow_ = new QWidget;
  auto* planningLayout = new QHBoxLayout(planningRow_);
  planningLayout->setContentsMargins(0, 0, 0, 0);
  progress_ = new QProgressBar;
  progress_->setFormat("Planning: %v of %m steps (%p%)");
  progress_->setToolTip(
      "The plan runs beside the window: the live loop and the canvas go on meanwhile");
  cancel_ = new QPushButton("Cancel");
  cancel_->setToolTip("Stop planning; the scene stays as it is");
  planningLayout->addWidget(progress_, 1);
  planningLayout->addWidget(cancel_);
  planningRow_->hide();
  outer_->addWidget(planningRow_);
  progressTimer_.setInterval(kProgressIntervalMs);
  connect(&progressTimer_, &QTimer::timeout, this, &RunControls::refreshProgress);
  connect(cancel_, &QPushButton::clicked, this, &RunControls::cancelPlanningRequested);
  connect(&document_, &SceneDocument::planningChanged, this, &RunControls::refreshPlanning);

  replan_.setSingleShot(true);
  replan_.setInterval(kReplanDelayMs);
  connect(&replan_, &QTimer::timeout, this, [this] {
    if (replansByItself())
      emit planRequested();
  });

  for (RunMode mode : {RunMode::Live, RunMode::Trajectory, RunMode::Rates}) {
    // A click toggles the button; the check must say the mode in effect, also when the
    // request changed nothing (the mode already on) or was refused.
    connect(modeButton(mode), &QToolButton::clicked, this, [this, mode] {
      emit modeRequested(mode);
      showMode();
    });
  }
  connect(play_, &QToolButton::clicked, this,
          [this] { emit runningRequested(!document_.running()); });
  connect(reset_, &QToolButton::clicked, this, [this] { emit resetRequested(); });
  connect(back_, &QToolButton::clicked, this, [this] { emit stepRequested(-1); });
  connect(forward_, &QToolButton::clicked, this, [this] { emit stepRequested(+1); });
  connect(plan_, &QPushButton::clicked, this, [this] { emit planRequested(); });
  connect(timeline_, &QSlider::valueChanged, this, [this](int value) {
    if (!refreshing_)
      emit cursorRequested(value);
  });
  for (NumberField* field : {period_, intervals_, deceleration_}) {
    connect(field, &NumberField::valueEdited, this,
            [this, field](double value) { emitPlan(field, value); });
    connect(field, &NumberField::entryRejected, this, &RunControls::showRefusal);
  }
  connect(integrator_, qOverload<int>(&QComboBox::activated), this, &RunControls::emitIntegrator);

  connect(&document_, &SceneDocument::sceneChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::modeChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::runningChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::trajectoryChanged, this, [this] {
    // Every run the session makes uses the scene's plan as it is at that moment.
    if (document_.trajectory())
      planOfRun_ = document_.scenario().plan;
    refresh();
  });
  connect(&document_, &SceneDocument::cursorChanged, this, &RunControls::refreshTimeline);
  connect(&document_, &SceneDocument::frameChanged, this, [this] {
    if (document_.mode() == RunMode::Live)
      time_->setText(QString("t = %1 s").arg(document_.liveTime(), 0, 'f', 2));
  });
  refresh();
}

void RunControls::showMode() {
  for (RunMode mode : {RunMode::Live, RunMode::Trajectory, RunMode::Rates})
    modeButton(mode)->setChecked(document_.mode() == mode);
}

QToolButton* RunControls::modeButton(RunMode mode) const {
  switch (mode) {
    case RunMode::Live:
      return live_;
    case RunMode::Trajectory:
      return trajectory_;
    case RunMode::Rates:
      return rates_;
  }
  return nullptr;
}

void RunControls::refreshPlanning() {
  const bool planning = document_.planning();
  if (planning == !planningRow_->isHidden())
    return;
  planningRow_->setVisible(planning);
  if (planning) {
    refreshProgress();
    progressTimer_.start();
  } else {
    progressTimer_.stop();
  }
  updateGeometry();  // the controls grow by a row while planning
}

void RunControls::refreshProgress() {
  // A QProgressBar counts in int: 5 arms of 10^7 + 1 steps still fit.
  progress_->setRange(0, static_cast<int>(std::max<long long>(1, document_.planStepsTotal())));
  progress_->setValue(static_cast<int>(document_.planStepsDone()));
}

void RunControls::refresh() {
  refreshing_ = true;
  const bool trajectory = document_.mode() == RunMode::Trajectory;
  showMode();
  play_->setIcon(
      style()->standardIcon(document_.running() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  back_->setEnabled(trajectory && document_.trajectory());
  timeline_->setEnabled(trajectory && document_.trajectory());
  // Outside trajectory mode nothing reads the plan until the next Plan: its fields rest.
  for (QWidget* field :
       std::initializer_list<QWidget*>{period_, intervals_, deceleration_, integrator_})
    field->setEnabled(trajectory);
  const TrajectoryPlan& plan = document_.scenario().plan;
  period_->setValue(plan.period);
  intervals_->setValue(plan.intervals);
  deceleration_->setValue(plan.deceleration);
  integrator_->setCurrentIndex(integrator_->findData(static_cast<int>(plan.integrator)));
  refreshing_ = false;
  refreshStaleness();
  refreshTimeline();
}

bool RunControls::planIsStale() const {
  return document_.trajectory().has_value() && !samePlan(planOfRun_, document_.scenario().plan);
}

bool RunControls::replansByItself() const {
  // A run of 10^7 steps takes many seconds and gigabytes, even beside the window: a keystroke
  // does not start one, a click does.
  return document_.mode() == RunMode::Trajectory && planIsStale() &&
         document_.scenario().plan.intervals <= kMaxAutoReplanIntervals;
}

void RunControls::refreshStaleness() {
  const bool stale = planIsStale();
  plan_->setStyleSheet(stale ? "QPushButton { color: #b03000; font-weight: bold; }" : QString());
  const QString planned = QString(
                              "The run on screen was planned with T = %1 s, N = %2, α = %3; "
                              "the fields now differ. ")
                              .arg(QString::fromStdString(formatNumber(planOfRun_.period)))
                              .arg(planOfRun_.intervals)
                              .arg(QString::fromStdString(formatNumber(planOfRun_.deceleration)));
  // Above the limit nothing plans without a click: the button says which click it waits for,
  // in the words of the status line, whether a stale run is on screen or none at all.
  const int intervals = document_.scenario().plan.intervals;
  const bool waits = intervals > kMaxAutoReplanIntervals && (stale || !document_.trajectory());
  const QString waitsText = QString::fromStdString(LabSession::waitsForPlan(intervals));
  const QString when =
      intervals <= kMaxAutoReplanIntervals
          ? QString("It re-plans %1 ms after an edit in trajectory mode; click to plan now.")
                .arg(kReplanDelayMs)
          : waitsText;
  plan_->setToolTip(stale ? planned + when : waits ? waitsText : QString(kPlanTip));
  plan_->setStatusTip(waits ? waitsText : QString());
}

void RunControls::showResult(const QString& problem) {
  if (problem.isEmpty()) {
    message_->clear();
    message_->hide();
    // The edit was taken: whatever else was refused before is no longer the question.
    for (NumberField* field : {period_, intervals_, deceleration_})
      if (field->showsRefusedEntry())
        field->discardEntry();
    return;
  }
  if (lastEdited_ != nullptr)
    lastEdited_->showRefused();
  showRefusal(problem);
}

QString RunControls::message() const {
  return message_->isHidden() ? QString() : message_->text();
}

void RunControls::showRefusal(const QString& message) {
  message_->setText(message);
  message_->show();
}

void RunControls::refreshTimeline() {
  refreshing_ = true;
  if (document_.mode() == RunMode::Trajectory && document_.trajectory()) {
    const TrajectoryResult& run = *document_.trajectory();
    timeline_->setRange(0, run.size() - 1);
    timeline_->setValue(document_.cursor());
    time_->setText(QString("t = %1 s  (k = %2)")
                       .arg(run.history.time(document_.cursor()), 0, 'f', 2)
                       .arg(document_.cursor() + 1));
  } else {
    timeline_->setRange(0, 0);
  }
  refreshing_ = false;
}

void RunControls::emitPlan(NumberField* field, double value) {
  if (refreshing_)
    return;
  lastEdited_ = field;
  // The other fields' values in effect; a refused entry in one of them is not sent.
  TrajectoryPlan plan = document_.scenario().plan;
  if (field == period_)
    plan.period = value;
  else if (field == intervals_)
    plan.intervals = static_cast<int>(value);
  else
    plan.deceleration = value;
  emit planParametersRequested(plan.period, plan.intervals, plan.deceleration, plan.integrator);
  if (replansByItself())
    replan_.start();  // a burst of edits plans once, after the last
}

void RunControls::emitIntegrator() {
  if (refreshing_)
    return;
  lastEdited_ = nullptr;
  const TrajectoryPlan& plan = document_.scenario().plan;
  emit planParametersRequested(plan.period, plan.intervals, plan.deceleration,
                               static_cast<Integrator>(integrator_->currentData().toInt()));
  if (replansByItself())
    replan_.start();
}

bool RunControls::twoRows() const {
  return rows_->direction() == QBoxLayout::TopToBottom;
}

QSize RunControls::minimumSizeHint() const {
  const QMargins margins = outer_->contentsMargins();
  const QSize transport = transport_->minimumSizeHint();
  const QSize plan = planFields_->minimumSizeHint();
  int height = twoRows() ? transport.height() + rows_->spacing() + plan.height()
                         : std::max(transport.height(), plan.height());
  for (const QWidget* row : std::initializer_list<const QWidget*>{message_, planningRow_})
    if (!row->isHidden())
      height += outer_->spacing() + row->minimumSizeHint().height();
  return QSize(std::max(transport.width(), plan.width()) + margins.left() + margins.right(),
               height + margins.top() + margins.bottom());
}

void RunControls::arrangeRows() {
  const QMargins margins = outer_->contentsMargins();
  const int oneRow = transport_->minimumSizeHint().width() + rows_->spacing() +
                     planFields_->sizeHint().width() + margins.left() + margins.right();
  const auto direction = width() >= oneRow ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
  if (rows_->direction() == direction)
    return;
  rows_->setDirection(direction);
  updateGeometry();  // the height changes; the parent's layout must hear of it
}

void RunControls::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrangeRows();
}

void RunControls::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  // A new font (presentation mode) changes how wide one row must be.
  if (event->type() == QEvent::FontChange)
    arrangeRows();
}

}  // namespace redlab::gui
