#pragma once
/// \file
/// The app's wording of a run summary (the core's structured messages, run_summary.h), through
/// Qt's tr() so that a translation reaches the status line: "Trajectory of 1000 steps (T = 10,
/// N = 1000, alpha = 2): reached the target, residual 0.001 mm".

#include <vector>

#include <QCoreApplication>
#include <QString>

#include "redlab/motion/run_summary.h"

namespace redlab::gui {

class RunSummaryText {
  Q_DECLARE_TR_FUNCTIONS(RunSummaryText)

 public:
  /// The summary as one line: the plan, a colon, the verdict, then the rest after semicolons.
  static QString line(const std::vector<RunMessage>& messages);
  /// One message as a phrase.
  static QString phrase(const RunMessage& message);
};

}  // namespace redlab::gui
