#include "controls/run_summary_text.h"

#include "redlab/text/number_format.h"

namespace redlab::gui {
namespace {

// Named for this file alone: the widgets build in unity batches.
QString summaryNumber(double value) {
  return QString::fromStdString(formatNumber(value));
}

// Fixed decimals; lengths arrive in m and are shown in mm.
QString summaryFixed(double value, int decimals) {
  return QString::fromStdString(formatFixed(value, decimals));
}

QString summaryMillimetres(double metres, int decimals) {
  return summaryFixed(1e3 * metres, decimals);
}

}  // namespace

QString RunSummaryText::phrase(const RunMessage& m) {
  switch (m.id) {
    case RunMessageId::LinePlan:
      return tr("Trajectory of %1 steps (T = %2, N = %3, alpha = %4)")
          .arg(m.count(0))
          .arg(summaryNumber(m.number(1)))
          .arg(m.count(2))
          .arg(summaryNumber(m.number(3)));
    case RunMessageId::PathPlan:
      return tr("Trajectory of %1 steps (T = %2, N = %3, %4, K_p = %5)")
          .arg(m.count(0))
          .arg(summaryNumber(m.number(1)))
          .arg(m.count(2))
          .arg(QString::fromStdString(m.text(3)))
          .arg(summaryNumber(m.number(4)));
    case RunMessageId::MethodFailed:
      return tr("the method failed: %1").arg(QString::fromStdString(m.text(0)));
    case RunMessageId::PathFollowed:
      return tr("largest path error %1 mm, ended %2 mm from the path's end")
          .arg(summaryMillimetres(m.number(0), 1), summaryMillimetres(m.number(1), 1));
    case RunMessageId::ReachedTarget:
      return tr("reached the target, residual %1 mm").arg(summaryMillimetres(m.number(0), 3));
    case RunMessageId::MissedTarget:
      return tr("did NOT reach the target, residual %1 mm").arg(summaryMillimetres(m.number(0), 1));
    case RunMessageId::ClosedPathDrift:
      return tr("closed path: drift |q(T) - q_1| %1").arg(summaryNumber(m.number(0)));
    case RunMessageId::TaskScale:
      return tr("task scale s >= %1 (%2 steps slowed)")
          .arg(summaryFixed(m.number(0), 3))
          .arg(m.count(1));
    case RunMessageId::CycleDrift: {
      QString text = tr("drift |q - q_1| per cycle:");
      for (std::size_t i = 0; i < m.args.size(); ++i)
        text += QLatin1Char(' ') + summaryNumber(m.number(i));
      return text;
    }
  }
  return {};
}

QString RunSummaryText::line(const std::vector<RunMessage>& messages) {
  QString text;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    if (i == 1)
      text += QStringLiteral(": ");
    else if (i > 1)
      text += QStringLiteral("; ");
    text += phrase(messages[i]);
  }
  return text;
}

}  // namespace redlab::gui
