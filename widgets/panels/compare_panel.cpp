#include "panels/compare_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

#include "canvas/canvas_style.h"
#include "document/scene_document.h"

namespace redlab::gui {
namespace {

QString millimetres(double metres) {
  return std::isfinite(metres) ? QString::number(1e3 * metres, 'f', 2) : QString("–");
}

}  // namespace

ComparePanel::ComparePanel(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  auto* hint = new QLabel(
      "Run other methods beside the scene's own: the variants follow the same target (live) "
      "or the same plan (trajectory) as dashed ghost arms. Set a method and its parameters in "
      "the Solver tab, then add it here.");
  hint->setWordWrap(true);
  layout->addWidget(hint);
  table_ = new QTableWidget(0, kColumnCount);
  table_->setHorizontalHeaderLabels({"Arm", "Status", "Error (mm)", "Max path dev. (mm)",
                                     "Max |dq/dt|", "Min clearance (mm)", "Limit viol.", "Contacts",
                                     "Solve (ms)", "Drift"});
  table_->horizontalHeaderItem(kErrorColumn)
      ->setToolTip("Live: the current distance to the target. Trajectory: |x_{N+1} - x^d|.");
  table_->horizontalHeaderItem(kClearanceColumn)
      ->setToolTip(
          "Smallest Box2D distance from a link to an obstacle's body (body_radius, by default "
          "r_o - 0.02 m)");
  table_->horizontalHeaderItem(kLimitColumn)
      ->setToolTip("Frames or samples with a joint outside its limits");
  table_->horizontalHeaderItem(kContactColumn)
      ->setToolTip(
          "Frames or samples with a link touching an obstacle's body (Box2D). A link inside the "
          "surface of influence r_o is no contact: that is where avoidance acts.");
  table_->horizontalHeaderItem(kSolveColumn)
      ->setToolTip("Live: mean per frame. Trajectory: the whole run of Sec. 2.3.");
  table_->horizontalHeaderItem(kDriftColumn)
      ->setToolTip(
          "A closed path (a circle, a polyline back on x_1): |q - q_1| after the last cycle, one "
          "norm over all joints (rad and m alike), as run --json's cycle_drift");
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  auto* buttons = new QHBoxLayout;
  add_ = new QPushButton("Add the current method");
  add_->setToolTip("Adds the Solver tab's method and parameters as a variant (at most 4)");
  remove_ = new QPushButton("Remove selected");
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  connect(add_, &QPushButton::clicked, this, [this] { emit addVariantRequested(QString()); });
  connect(remove_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow();
    if (row >= 1)  // row 0 is the scene itself
      emit removeVariantRequested(row - 1);
  });
  connect(&document_, &SceneDocument::comparisonChanged, this, &ComparePanel::refresh);
  connect(&document_, &SceneDocument::cursorChanged, this, &ComparePanel::refresh);
  timer_.setInterval(250);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (isVisible() && document_.running())
      refresh();
  });
  timer_.start();
  refresh();
}

void ComparePanel::refresh() {
  const std::vector<ComparisonFigures> rows = document_.comparison();
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const ComparisonFigures& f = rows[r];
    const QString status =
        f.failed ? QString("failed: %1").arg(QString::fromStdString(f.message))
                 : (document_.mode() == RunMode::Trajectory
                        ? (f.reachedTarget ? QString("reached") : QString("not reached"))
                        : QString("ok"));
    const QString cells[] = {
        QString::fromStdString(f.label),
        status,
        millimetres(f.finalError),
        document_.mode() == RunMode::Trajectory ? millimetres(f.largestDeviation) : QString("–"),
        QString::number(f.largestJointRate, 'f', 3),
        millimetres(f.smallestClearance),
        QString::number(f.limitViolations),
        QString::number(f.collidingSteps),
        QString::number(f.solveMillis, 'f', 3),
        f.cycleDrift ? QString::number(*f.cycleDrift, 'g', 4) : QString("–")};
    for (int c = 0; c < kColumnCount; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c > kStatusColumn)  // the figures
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (c == kStatusColumn)
        item->setToolTip(status);
      if (c == kArmColumn)
        item->setForeground(r == 0 ? style::kBlue : style::ghostColour(r - 1).darker(140));
      table_->setItem(r, c, item);
    }
  }
  remove_->setEnabled(rows.size() > 1);
}

}  // namespace redlab::gui
