// The Path menu: a path drawn with the mouse, the straight line, a circle around the target and
// its cycles and direction. Apart from the other menus because its actions build paths.
#include <QAction>
#include <QActionGroup>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "main_menus.h"
#include "main_window.h"

namespace redlab::gui {
namespace {

// The cycles the menu offers; a file may give any K from 1 on.
constexpr int kMenuCycles[] = {1, 2, 3, 5};

}  // namespace

void MainMenus::buildPathMenu() {
  SceneDocument& document = window_.document();
  ArmCanvas* canvas = window_.canvas();
  QMenu* path = window_.menuBar()->addMenu("Pat&h");
  path->setObjectName("pathMenu");
  QAction* draw = path->addAction("&Draw with the mouse");
  draw->setObjectName("path-draw");
  draw->setCheckable(true);
  draw->setShortcut(QKeySequence(Qt::Key_D));
  draw->setToolTip("Press and drag on the canvas; the run then follows the path (Esc: cancel)");
  connect(draw, &QAction::toggled, canvas, &ArmCanvas::setDrawingPath);
  connect(canvas, &ArmCanvas::drawingPathChanged, draw, &QAction::setChecked);
  path->addAction("&Straight line to the target", this,
                  [this, &document] { showResult_(document.setPath(TrajectoryPath{})); })
      ->setObjectName("path-line");
  path->addAction("&Circle around the target", this,
                  [this, &document] {
                    // Around the scene's planned x^d, through the start posture's
                    // end-effector x_1 (where every run starts); a circle already there
                    // keeps its centre, since its x^d is x_1 itself. One that leaves the
                    // reach is shrunk toward x_1 until it fits, and the status says so.
                    TrajectoryPath circle;
                    circle.type = PathType::Circle;
                    circle.centre = document.session().sceneTarget().head<2>();
                    const TrajectoryPath& current = document.scenario().plan.path;
                    if (current.type == PathType::Circle) {
                      circle.centre = current.centre;
                      circle.cycles = current.cycles;
                      circle.direction = current.direction;
                    }
                    showResult_(document.setPath(circle, true));
                  })
      ->setObjectName("path-circle");
  QMenu* cycles = path->addMenu("Circle c&ycles");
  cycles->setObjectName("pathCyclesMenu");
  // The K of the scene's circle is ticked, after a load and an undo too; none for a line.
  auto* cycleGroup = new QActionGroup(cycles);
  cycleGroup->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  for (int k : kMenuCycles) {
    QAction* action = cycles->addAction(QString::number(k), this, [this, &document, k] {
      TrajectoryPath circle = document.scenario().plan.path;
      if (circle.type != PathType::Circle) {
        showResult_("cycles: the path is not a circle (Path > Circle around the target)");
        return;
      }
      circle.cycles = k;
      showResult_(document.setPath(circle));
    });
    action->setObjectName(QString("path-cycles-%1").arg(k));
    action->setCheckable(true);
    action->setData(k);
    cycleGroup->addAction(action);
  }
  const auto tickCycles = [cycleGroup, &document] {
    const TrajectoryPath& current = document.scenario().plan.path;
    for (QAction* action : cycleGroup->actions())
      action->setChecked(current.type == PathType::Circle &&
                         action->data().toInt() == current.cycles);
  };
  // A refused choice must not stay ticked: the tick follows the scene, not the click.
  connect(cycleGroup, &QActionGroup::triggered, this, tickCycles);
  connect(&document, &SceneDocument::sceneChanged, this, tickCycles);
  tickCycles();
  path->addAction(
          "Reverse the circle's direction", this,
          [this, &document] {
            TrajectoryPath circle = document.scenario().plan.path;
            if (circle.type != PathType::Circle) {
              showResult_("direction: the path is not a circle (Path > Circle around the target)");
              return;
            }
            circle.direction = circle.direction == CircleDirection::Clockwise
                                   ? CircleDirection::CounterClockwise
                                   : CircleDirection::Clockwise;
            showResult_(document.setPath(circle));
          })
      ->setObjectName("path-reverse");
}

}  // namespace redlab::gui
