// ArmCanvas's menus: the legend's (shown or hidden, its corner), which the View menu shows too,
// and the context menu of a right click (add or remove an obstacle, its velocity, the target,
// fit, the legend).
#include <QAction>
#include <QActionGroup>
#include <QContextMenuEvent>
#include <QInputDialog>
#include <QKeySequence>
#include <QLineEdit>
#include <QMenu>

#include <utility>

#include "canvas/arm_canvas.h"
#include "controls/number_list.h"
#include "document/scene_document.h"

namespace redlab::gui {

void ArmCanvas::setLegendVisible(bool on) {
  const bool changed = overlays_.legend != on;
  overlays_.legend = on;
  if (legendAction_->isChecked() != on)
    legendAction_->setChecked(on);
  if (changed && viewIsFit_)
    fitToScene();
  update();
}

void ArmCanvas::setLegendCorner(Qt::Corner corner) {
  const bool changed = overlays_.legendCorner != corner;
  overlays_.legendCorner = corner;
  for (const auto& [where, action] : cornerActions_)
    if (where == corner && !action->isChecked())
      action->setChecked(true);
  if (changed && viewIsFit_)
    fitToScene();
  update();
}

void ArmCanvas::buildLegendMenu() {
  legendMenu_ = new QMenu("&Legend", this);
  legendAction_ = legendMenu_->addAction("Show &legend");
  legendAction_->setCheckable(true);
  legendAction_->setChecked(overlays_.legend);
  legendAction_->setShortcut(QKeySequence(Qt::Key_L));
  // Also the canvas's own action: the key works wherever the View menu is not.
  addAction(legendAction_);
  connect(legendAction_, &QAction::toggled, this, &ArmCanvas::setLegendVisible);
  legendMenu_->addSeparator();
  auto* corners = new QActionGroup(legendMenu_);
  const std::pair<Qt::Corner, const char*> places[] = {{Qt::TopLeftCorner, "Top &left"},
                                                       {Qt::TopRightCorner, "Top &right"},
                                                       {Qt::BottomLeftCorner, "&Bottom left"},
                                                       {Qt::BottomRightCorner, "Bottom ri&ght"}};
  for (const auto& [corner, text] : places) {
    QAction* action = legendMenu_->addAction(text);
    action->setCheckable(true);
    action->setChecked(corner == overlays_.legendCorner);
    corners->addAction(action);
    const Qt::Corner where = corner;
    connect(action, &QAction::triggered, this, [this, where] { setLegendCorner(where); });
    cornerActions_.emplace_back(corner, action);
  }
}

void ArmCanvas::contextMenuEvent(QContextMenuEvent* event) {
  const CanvasHandle handle = handleAt(event->pos());
  const Eigen::Vector2d world = view_.toWorld(event->pos());
  QMenu menu(this);
  if (handle.isObstacle()) {
    const int index = handle.index;
    menu.addAction(QString("Remove obstacle O%1").arg(index + 1),
                   [this, index] { emit removeObstacleRequested(index); });
    const Eigen::Vector2d velocity = document_.obstacles()[index].velocity;
    menu.addAction(QString("Set velocity of O%1…").arg(index + 1), [this, index, velocity] {
      bool ok = false;
      const QString text = QInputDialog::getText(
          this, "Obstacle velocity",
          QString("Velocity of O%1, x-dot_o = (vx, vy) in m/s (it enters Eq. 2.106):")
              .arg(index + 1),
          QLineEdit::Normal, formatNumberList(velocity), &ok);
      if (!ok)
        return;
      const NumberListParse parsed = parseNumberList(text, 2, false, /*anySign=*/true);
      if (parsed.problem.isEmpty())
        emit obstacleVelocityRequested(index, Eigen::Vector2d(parsed.values[0], parsed.values[1]));
      else
        showBanner("Obstacle velocity refused: " + parsed.problem);
    });
    if (velocity.squaredNorm() > 0.0)
      menu.addAction(QString("Stop O%1").arg(index + 1), [this, index] {
        emit obstacleVelocityRequested(index, Eigen::Vector2d::Zero());
      });
  } else {
    menu.addAction("Add obstacle here", [this, world] { emit addObstacleRequested(world); });
  }
  menu.addAction("Move target here", [this, world] { emit targetDragRequested(world); });
  menu.addSeparator();
  menu.addAction("Fit to scene\tF", [this] { fitToScene(); });
  menu.addMenu(legendMenu_);
  menu.exec(event->globalPos());
}

}  // namespace redlab::gui
