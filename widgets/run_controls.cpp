#include "run_controls.h"

#include <algorithm>

#include <QBoxLayout>
#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>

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

}  // namespace

RunControls::RunControls(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  rows_ = new QBoxLayout(QBoxLayout::LeftToRight, this);
  rows_->setContentsMargins(6, 2, 6, 2);
  rows_->setSpacing(8);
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
  auto* modes = new QButtonGroup(this);
  modes->setExclusive(true);
  for (QToolButton* button : {live_, trajectory_, rates_}) {
    modes->addButton(button);
    layout->addWidget(button);
  }
  layout->addSpacing(8);

  reset_ = makeButton(this, QStyle::SP_MediaSkipBackward, "Reset (Home)");
  back_ = makeButton(this, QStyle::SP_MediaSeekBackward, "Step back one Δt (Left)");
  play_ = makeButton(this, QStyle::SP_MediaPlay, "Play / pause (Space)");
  forward_ = makeButton(this, QStyle::SP_MediaSeekForward, "Step forward one Δt (Right)");
  for (QToolButton* button : {reset_, back_, play_, forward_})
    layout->addWidget(button);

  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setMinimumWidth(160);
  timeline_->setToolTip("Timeline of the planned run: drag to scrub");
  layout->addWidget(timeline_, 1);
  time_ = new QLabel;
  time_->setMinimumWidth(170);
  layout->addWidget(time_);

  auto* planLayout = new QHBoxLayout(planFields_);
  planLayout->setContentsMargins(0, 0, 0, 0);

  period_ = new QDoubleSpinBox;
  period_->setRange(0.01, 1e4);
  period_->setDecimals(2);
  period_->setSuffix(" s");
  period_->setKeyboardTracking(false);
  period_->setToolTip("T: duration of the run (Sec. 2.3, step 1). Allowed: 0.01 to 10000 s");
  intervals_ = new QSpinBox;
  intervals_->setRange(1, SceneDocument::kMaxIntervals);
  intervals_->setKeyboardTracking(false);
  intervals_->setToolTip(QString("N: number of intervals, Δt = T/N. Allowed: 1 to %1")
                             .arg(SceneDocument::kMaxIntervals));
  deceleration_ = new QDoubleSpinBox;
  deceleration_->setRange(0.1, 100.0);
  deceleration_->setDecimals(2);
  deceleration_->setKeyboardTracking(false);
  deceleration_->setToolTip("α of Eq. 2.69: the deceleration factor (the book uses 2 and 3)");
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
  plan_->setToolTip("Plan and run Sec. 2.3 from the current posture to the target");
  planLayout->addWidget(plan_);

  planLayout->addStretch(1);  // in its own row the fields stay together on the left

  connect(live_, &QToolButton::clicked, this, [this] { emit modeRequested(RunMode::Live); });
  connect(trajectory_, &QToolButton::clicked, this,
          [this] { emit modeRequested(RunMode::Trajectory); });
  connect(rates_, &QToolButton::clicked, this, [this] { emit modeRequested(RunMode::Rates); });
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
  connect(period_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &RunControls::emitPlan);
  connect(intervals_, qOverload<int>(&QSpinBox::valueChanged), this, &RunControls::emitPlan);
  connect(deceleration_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &RunControls::emitPlan);
  connect(integrator_, qOverload<int>(&QComboBox::activated), this, &RunControls::emitPlan);

  connect(&document_, &SceneDocument::sceneChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::modeChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::runningChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::trajectoryChanged, this, &RunControls::refresh);
  connect(&document_, &SceneDocument::cursorChanged, this, &RunControls::refreshTimeline);
  connect(&document_, &SceneDocument::frameChanged, this, [this] {
    if (document_.mode() == RunMode::Live)
      time_->setText(QString("t = %1 s").arg(document_.liveTime(), 0, 'f', 2));
  });
  refresh();
}

void RunControls::refresh() {
  refreshing_ = true;
  const bool trajectory = document_.mode() == RunMode::Trajectory;
  live_->setChecked(document_.mode() == RunMode::Live);
  trajectory_->setChecked(trajectory);
  rates_->setChecked(document_.mode() == RunMode::Rates);
  play_->setIcon(
      style()->standardIcon(document_.running() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  back_->setEnabled(trajectory && document_.trajectory());
  timeline_->setEnabled(trajectory && document_.trajectory());
  const TrajectoryPlan& plan = document_.scenario().plan;
  period_->setValue(plan.period);
  intervals_->setValue(plan.intervals);
  deceleration_->setValue(plan.deceleration);
  integrator_->setCurrentIndex(integrator_->findData(static_cast<int>(plan.integrator)));
  refreshing_ = false;
  refreshTimeline();
}

void RunControls::refreshTimeline() {
  refreshing_ = true;
  if (document_.mode() == RunMode::Trajectory && document_.trajectory()) {
    const TrajectoryResult& run = *document_.trajectory();
    timeline_->setRange(0, run.size() - 1);
    timeline_->setValue(document_.cursor());
    time_->setText(QString("t = %1 s  (k = %2)")
                       .arg(run.history.time[document_.cursor()], 0, 'f', 2)
                       .arg(document_.cursor() + 1));
  } else {
    timeline_->setRange(0, 0);
  }
  refreshing_ = false;
}

void RunControls::emitPlan() {
  if (refreshing_)
    return;
  emit planParametersRequested(period_->value(), intervals_->value(), deceleration_->value(),
                               static_cast<Integrator>(integrator_->currentData().toInt()));
}

bool RunControls::twoRows() const {
  return rows_->direction() == QBoxLayout::TopToBottom;
}

QSize RunControls::minimumSizeHint() const {
  const QMargins margins = rows_->contentsMargins();
  const QSize transport = transport_->minimumSizeHint();
  const QSize plan = planFields_->minimumSizeHint();
  const int height = twoRows() ? transport.height() + rows_->spacing() + plan.height()
                               : std::max(transport.height(), plan.height());
  return QSize(std::max(transport.width(), plan.width()) + margins.left() + margins.right(),
               height + margins.top() + margins.bottom());
}

void RunControls::arrangeRows() {
  const QMargins margins = rows_->contentsMargins();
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
