#include "panels/status_readout.h"

#include <QHBoxLayout>
#include <QLabel>

#include "controls/status_label.h"

#include <cmath>
#include <limits>
#include <optional>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"

namespace redlab::gui {
namespace {

QString formatReadout(double value, int decimals) {
  return std::isfinite(value) ? QString::number(value, 'f', decimals) : QString("–");
}

}  // namespace

StatusReadout::StatusReadout(const SceneDocument& document, const ArmCanvas& canvas,
                             QWidget* parent)
    : QWidget(parent), document_(document), canvas_(canvas) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  // Two lines at most: it wraps rather than claims the width (with presentation mode's large
  // text the figures would otherwise squeeze the status message to a sliver), and it keeps its
  // height, so the canvas above does not jump as the figures change.
  label_ = new StatusLabel(2);
  label_->setTextFormat(Qt::RichText);
  label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  layout->addWidget(label_);
  connect(&document_, &SceneDocument::frameChanged, this, [this] { ++frames_; });
  timer_.setInterval(250);
  connect(&timer_, &QTimer::timeout, this, &StatusReadout::refresh);
  timer_.start();
  clock_.start();
  refresh();
}

QString StatusReadout::text() const {
  return label_->fullText();
}

void StatusReadout::refresh() {
  const double seconds = 1e-3 * static_cast<double>(clock_.restart());
  framesPerSecond_ = seconds > 0.0 ? frames_ / seconds : 0.0;
  frames_ = 0;

  QStringList parts;
  parts << QString("<b>%1</b>").arg(methodInfo(document_.settings().method).key);
  const bool trajectory = document_.mode() == RunMode::Trajectory && document_.trajectory();
  double error = 0.0;
  bool pathError = false;
  double smallest = std::numeric_limits<double>::quiet_NaN();
  QStringList active;
  if (trajectory) {
    const TrajectoryResult& run = *document_.trajectory();
    const int k = document_.cursor();
    // Along a path the error that matters is the distance from x_d(t), not from its end.
    const std::optional<Eigen::Vector2d> desired = document_.session().desiredPositionAtCursor();
    pathError = desired.has_value();
    error = ((desired ? *desired : Eigen::Vector2d(document_.plannedTarget().head<2>())) -
             run.history.x().col(k).head<2>())
                .norm();
    if (run.history.singularValues().rows() > 0)
      smallest = run.history.singularValues().col(k).minCoeff();
  } else {
    const LiveStepResult& step = document_.lastStep();
    const Eigen::VectorXd& taskError = step.rates.resolution.taskError;
    if (document_.mode() == RunMode::Rates)
      // A failed resolution has no q-dot whose error could be shown: "–", not 0.
      error = step.ok() && taskError.size() >= 2 ? taskError.head<2>().norm()
                                                 : std::numeric_limits<double>::quiet_NaN();
    else
      error = (document_.target().head<2>() - document_.endEffector().head<2>()).norm();
    if (step.rates.resolution.singularValues.size() > 0)
      smallest = step.rates.resolution.singularValues.minCoeff();
  }
  // The tasks the matrix inspector shows the weights of: one evaluation, the session's.
  for (const std::string& name : activeTaskNames(document_.session().shownRates()))
    active << QString::fromStdString(name);
  if (document_.mode() == RunMode::Rates)
    parts << QString("|J dq/dt − ẋ| %1 mm/s").arg(formatReadout(1e3 * error, 2));
  else
    parts << QString(pathError ? "|x − x_d(t)| %1 mm" : "error %1 mm")
                 .arg(formatReadout(1e3 * error, 2));
  parts << QString("σ<sub>min</sub> %1").arg(formatReadout(smallest, 4));
  parts << QString("active: %1").arg(active.isEmpty() ? QString("none") : active.join(", "));
  const CollisionReport& report = document_.collisions();
  int touching = 0;
  for (const LinkObstacleContact& pair : report.pairs)
    touching += pair.overlapping ? 1 : 0;
  if (report.pairs.empty())
    parts << "no obstacles";
  else if (touching > 0)
    parts << QString("<span style='color:#b03000'><b>%1 contact%2</b></span>")
                 .arg(touching)
                 .arg(touching == 1 ? "" : "s");
  else
    parts << QString("clearance %1 mm").arg(formatReadout(1e3 * report.minClearance, 1));
  // The planned run's own counts beside the frame's, the figures `redundancy-cli run` prints
  // as "Body contacts" and "Inside the SOI" (run_report.h): a link inside r_o is where the
  // avoidance acts, not a contact.
  const std::optional<RunReport>& run = document_.session().runReport();
  if (trajectory && run && !document_.obstacles().empty())
    parts << QString("run: contacts %1, inside SOI %2 of %3 steps")
                 .arg(run->contacts.collidingSteps)
                 .arg(run->soiSteps)
                 .arg(document_.trajectory()->recordedSteps);
  const FrameTiming& timing = document_.timing();
  parts << QString("solver %1 µs, Box2D %2 µs, paint %3 ms")
               .arg(formatReadout(timing.solverMicros, 0))
               .arg(formatReadout(timing.collisionMicros, 0))
               .arg(formatReadout(canvas_.lastPaintMillis(), 1));
  parts << QString("%1 fps").arg(formatReadout(framesPerSecond_, 0));
  label_->showText(parts.join("  ·  "));
}

}  // namespace redlab::gui
