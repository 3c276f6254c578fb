// View > Workspace and View > Singularities: the shading comes from a
// worker thread after the action is toggled, follows arm edits (and only them), a newer edit
// cancels the computation of an older one, closing the window mid-computation neither hangs
// nor crashes, and switching the views off leaves the canvas exactly as it was.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include <Eigen/SVD>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_style.h"
#include "canvas/workspace_overlay.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "redlab/kinematics/kinematics.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::WindowTest;

// Long enough for a 7R map at 512 cells on a loaded machine, several times over.
constexpr int kWorkerTimeoutMs = 20000;

// Two revolute links without limits: the workspace is the annulus |l1 - l2| <= r <= l1 + l2.
ArmModel twoLinkArm(double l1, double l2) {
  ArmModel arm;
  arm.name = "2R";
  arm.joints = {Joint{JointType::Revolute, l1, std::nullopt},
                Joint{JointType::Revolute, l2, std::nullopt}};
  return arm;
}

QAction* viewAction(const MainWindow& window, const char* name) {
  QAction* action = window.findChild<QAction*>(name);
  EXPECT_NE(action, nullptr) << name;
  return action;
}

// The overlay alone painted on white through `view`.
QImage paintedOverlay(const WorkspaceOverlay& overlay, const ViewTransform& view, QSize size) {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  QPainter painter(&image);
  overlay.paint(painter, view, size);
  return image;
}

class WorkspaceViewTest : public WindowTest {
 protected:
  const WorkspaceOverlay& overlay() { return window_.canvas()->workspace(); }
  QAction* workspaceAction() { return viewAction(window_, "viewWorkspace"); }
  QAction* singularAction() { return viewAction(window_, "viewSingularities"); }
  // Lets the window's deferred layout (balanceDocks()) give the canvas its size, so that two
  // grabs of the canvas compare the same pixels.
  void settle() {
    QTest::qWait(50);
    const QSize size = window_.canvas()->size();
    QTest::qWait(50);
    ASSERT_EQ(window_.canvas()->size(), size);
  }
  // Waits for the worker to install a map and fails the test if it does not in time.
  void waitForMap() { QTRY_VERIFY_WITH_TIMEOUT(!overlay().computing(), kWorkerTimeoutMs); }
};

TEST_F(WorkspaceViewTest, TheActionShowsTheShadingOnceTheWorkerHasFinished) {
  ASSERT_EQ(window_.newScene("7R"), "");
  // A new scene opens on its run; the shading is compared on the still live picture.
  ASSERT_EQ(document().setMode(RunMode::Live), "");
  settle();
  // A pan (middle button) first: a fitted view would be fitted again around the taller legend,
  // and every pixel would move.
  ArmCanvas* canvas = window_.canvas();
  QTest::mousePress(canvas, Qt::MiddleButton, {}, QPoint(20, 20));
  QMouseEvent move(QEvent::MouseMove, QPointF(21, 21), canvas->mapToGlobal(QPoint(21, 21)),
                   Qt::NoButton, Qt::MiddleButton, Qt::NoModifier);
  QApplication::sendEvent(canvas, &move);
  QTest::mouseRelease(canvas, Qt::MiddleButton, {}, QPoint(21, 21));
  const QImage before = window_.canvas()->grab().toImage();
  const QRectF legendBox = window_.canvas()->legendRect();

  workspaceAction()->trigger();
  // The request returns at once: the map is computed on the worker thread.
  EXPECT_TRUE(overlay().computing());
  EXPECT_EQ(overlay().installedMaps(), 0);
  waitForMap();
  ASSERT_EQ(overlay().installedMaps(), 1);
  ASSERT_TRUE(overlay().map().complete);
  EXPECT_EQ(overlay().map().cells, WorkspaceOverlay::cellsFor(window_.canvas()->size()));
  // A legend row for it: the legend is laid out again (taller, or briefer and smaller where
  // it would cover too much of the canvas).
  EXPECT_FALSE(overlay().legendRows().empty());
  EXPECT_NE(window_.canvas()->legendRect(), legendBox);

  // The canvas is tinted inside the reach disc and untouched well outside it (away from the
  // legend, which gained a row).
  const QImage after = window_.canvas()->grab().toImage();
  ASSERT_EQ(after.size(), before.size());
  const ViewTransform& view = window_.canvas()->view();
  const QRectF legend = window_.canvas()->legendRect().adjusted(-2, -2, 2, 2);
  // On a small canvas the taller legend is written smaller: where it was is not compared either.
  const QRectF legendBefore = legendBox.adjusted(-2, -2, 2, 2);
  const double reach = overlay().map().reach;
  // Pixels of plain background before, in reachable cells: the ones nothing else covers.
  const QRgb background = style::kBackground.rgb();
  int tinted = 0;
  int reachableInside = 0;
  for (int y = 0; y < after.height(); y += 3) {
    for (int x = 0; x < after.width(); x += 3) {
      if (legend.contains(QPointF(x, y)) || legendBefore.contains(QPointF(x, y)))
        continue;
      const Eigen::Vector2d world = view.toWorld(QPointF(x, y));
      const bool changed = after.pixel(x, y) != before.pixel(x, y);
      if (world.norm() > reach + 3.0 * overlay().map().cellSize) {
        EXPECT_FALSE(changed) << "pixel " << x << ", " << y << " outside the reach";
      } else if (overlay().map().reachable[overlay().map().cellAt(world)] &&
                 before.pixel(x, y) == background) {
        ++reachableInside;
        const QColor c = after.pixelColor(x, y);
        tinted += changed && c.blue() > c.red() + 10 ? 1 : 0;
      }
    }
  }
  ASSERT_GT(reachableInside, 1000);
  // All but a few at the disc's smoothed edge turn blue.
  EXPECT_GT(tinted, 0.99 * reachableInside) << tinted << " of " << reachableInside;
}

TEST_F(WorkspaceViewTest, AnArmEditRecomputesAndATwoLinkArmShadesItsAnnulus) {
  workspaceAction()->trigger();
  waitForMap();
  const QImage first = overlay().reachableImage();
  const int maps = overlay().installedMaps();

  const double l1 = 0.6;
  const double l2 = 0.35;
  ASSERT_EQ(document().setArm(twoLinkArm(l1, l2)), "");
  EXPECT_TRUE(overlay().computing()) << "an arm edit starts a computation";
  waitForMap();
  EXPECT_EQ(overlay().installedMaps(), maps + 1);
  EXPECT_NE(overlay().reachableImage(), first);

  // Every cell clear of the two circles by a cell and a half is shaded exactly when its
  // centre lies in the annulus, in the map and in the image (row 0 at the top).
  const WorkspaceMap& map = overlay().map();
  const QImage& image = overlay().reachableImage();
  ASSERT_EQ(image.width(), map.cells);
  const double inner = std::abs(l1 - l2);
  const double outer = l1 + l2;
  const double margin = 1.5 * map.cellSize;
  int checked = 0;
  for (int row = 0; row < map.cells; ++row) {
    for (int column = 0; column < map.cells; ++column) {
      const double r = map.cellCentre(column, row).norm();
      if (std::abs(r - inner) < margin || std::abs(r - outer) < margin)
        continue;
      const bool inside = r > inner && r < outer;
      ++checked;
      ASSERT_EQ(map.reachable[map.index(column, row)] != 0, inside) << column << ", " << row;
      ASSERT_EQ(qAlpha(image.pixel(column, map.cells - 1 - row)) != 0, inside)
          << column << ", " << row;
    }
  }
  EXPECT_GT(checked, map.cells * map.cells / 2);

  // The painted image lies where the view puts the world: a point in the annulus is tinted,
  // one inside the hole and one beyond the reach are not.
  ViewTransform view;
  const QSize size(400, 400);
  view.fit(Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 1.0), QSizeF(size));
  const QImage painted = paintedOverlay(overlay(), view, size);
  const auto tintedAt = [&](const Eigen::Vector2d& p) {
    const QPoint pixel = view.toPixels(p).toPoint();
    return painted.pixel(pixel) != qRgb(255, 255, 255);
  };
  EXPECT_TRUE(tintedAt({0.5 * (inner + outer), 0.0}));
  EXPECT_TRUE(tintedAt({0.0, -0.5 * (inner + outer)}));
  EXPECT_FALSE(tintedAt({0.5 * inner, 0.0}));
  EXPECT_FALSE(tintedAt({0.0, outer + 0.05}));

  // The hover line says it too, away from every handle.
  ArmCanvas* canvas = window_.canvas();
  const auto hoverAt = [&](const Eigen::Vector2d& p) {
    QSignalSpy hover(canvas, &ArmCanvas::hoverTextChanged);
    const QPointF pixel = canvas->view().toPixels(p);
    QMouseEvent move(QEvent::MouseMove, pixel, canvas->mapToGlobal(pixel.toPoint()), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &move);
    return hover.isEmpty() ? QString() : hover.last().at(0).toString();
  };
  const Eigen::Vector2d awayFromTheArm =
      -0.5 * (inner + outer) *
      framePoints(document().model(), document().posture()).col(2).normalized();
  EXPECT_TRUE(hoverAt(awayFromTheArm).contains("reachable within the limits"))
      << hoverAt(awayFromTheArm).toStdString();
  EXPECT_TRUE(hoverAt(Eigen::Vector2d(0.0, outer + 0.05)).contains("out of reach"));

  // Undo brings the old arm back, and its map with it.
  window_.undo().stack().undo();
  EXPECT_TRUE(overlay().computing());
  waitForMap();
  EXPECT_EQ(overlay().reachableImage(), first);
}

TEST_F(WorkspaceViewTest, OnlyWhatTheMapDependsOnRecomputesIt) {
  workspaceAction()->trigger();
  waitForMap();
  const int maps = overlay().installedMaps();
  // A target, a posture, an obstacle and a limit's buffer leave the map as it is.
  ASSERT_EQ(document().setTarget(Eigen::Vector2d(0.3, 0.4)), "");
  ASSERT_EQ(document().setPosture(Eigen::VectorXd::Constant(document().model().dof(), 0.2)), "");
  ASSERT_EQ(document().addObstacle(Eigen::Vector2d(0.9, 0.9), 0.1), "");
  int limited = -1;
  for (int j = 0; j < document().model().dof() && limited < 0; ++j)
    if (document().model().joints[j].limits)
      limited = j;
  ASSERT_GE(limited, 0);
  JointLimits limits = *document().model().joints[limited].limits;
  limits.buffer *= 0.5;
  ASSERT_EQ(document().setJointLimits(limited, limits), "");
  EXPECT_FALSE(overlay().computing());
  // The limit itself does.
  limits.upper = 0.5 * (limits.lower + limits.upper);
  ASSERT_EQ(document().setJointLimits(limited, limits), "");
  EXPECT_TRUE(overlay().computing());
  waitForMap();
  EXPECT_EQ(overlay().installedMaps(), maps + 1);
  // File > New and opening a scenario are arm edits too. They ask about the edits above first:
  // the answer here lets those go.
  window_.setUnsavedChangesQuestion([](MainWindow&) { return QMessageBox::Discard; });
  ASSERT_EQ(window_.newScene("4R"), "");
  EXPECT_TRUE(overlay().computing());
  waitForMap();
  ASSERT_EQ(window_.openScenario(":/scenarios/example-2.2a.json"), "");
  EXPECT_TRUE(overlay().computing());
  waitForMap();
  EXPECT_EQ(overlay().installedMaps(), maps + 3);
}

TEST_F(WorkspaceViewTest, ANewerEditCancelsTheOlderComputation) {
  ASSERT_EQ(window_.newScene("7R"), "");
  workspaceAction()->trigger();
  ASSERT_TRUE(overlay().computing());
  // Three edits before the first computation can report (its result comes through the event
  // loop, which does not run here): the first computation is cancelled, the requests of the
  // first two edits never start, the third one's is installed.
  ArmModel arm = document().model();
  for (double length : {0.25, 0.3, 0.15}) {
    for (Joint& joint : arm.joints)
      joint.length = length;
    ASSERT_EQ(document().setArm(arm), "");
  }
  waitForMap();
  EXPECT_EQ(overlay().installedMaps(), 1) << "only the newest arm's map is installed";
  EXPECT_EQ(overlay().droppedComputations(), 3);
  EXPECT_NEAR(overlay().map().reach, 7 * 0.15, 1e-6);
  EXPECT_TRUE(overlay().map().complete);
}

TEST_F(WorkspaceViewTest, BackToTheKeptArmCancelsWithoutWaiting) {
  workspaceAction()->trigger();
  waitForMap();
  const QImage kept = overlay().reachableImage();
  const int maps = overlay().installedMaps();
  const int dropped = overlay().droppedComputations();
  ArmModel arm = document().model();
  arm.joints.back().length += 0.2;
  ASSERT_EQ(document().setArm(arm), "");
  ASSERT_TRUE(overlay().computing());
  // Undo before the computation ends: the kept map is the arm's again, nothing is awaited.
  window_.undo().stack().undo();
  EXPECT_FALSE(overlay().computing());
  QTRY_COMPARE_WITH_TIMEOUT(overlay().droppedComputations(), dropped + 1, kWorkerTimeoutMs);
  EXPECT_EQ(overlay().installedMaps(), maps);
  EXPECT_EQ(overlay().reachableImage(), kept);
}

TEST_F(WorkspaceViewTest, SingularitiesAreHatchedWhereSigmaMinIsBelowTheThreshold) {
  // Short links: the bands where sigma_min < 0.05 m are several cells wide (with 0.6 and
  // 0.35 m they would be about one).
  const double l1 = 0.3;
  const double l2 = 0.2;
  const ArmModel arm = twoLinkArm(l1, l2);
  ASSERT_EQ(document().setArm(arm), "");
  singularAction()->trigger();
  waitForMap();
  ASSERT_TRUE(overlay().showsSingular());
  ASSERT_FALSE(overlay().showsReachable());
  const WorkspaceMap& map = overlay().map();
  const double h = map.cellSize;
  const double threshold = WorkspaceOverlay::kSingularityThreshold;

  // sigma_min(J_e) of a 2R arm depends on the tip's radius r alone (q1 turns J_e rigidly):
  // the elbow angle reaching r, then the Jacobian's smaller singular value.
  const auto sigmaMinAt = [&](double r) {
    const double c = (r * r - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    const Eigen::Vector2d q(0.0, std::acos(std::clamp(c, -1.0, 1.0)));
    return Eigen::JacobiSVD<Eigen::MatrixXd>(endEffectorJacobian(arm, q, TaskSpace::Position))
        .singularValues()
        .minCoeff();
  };
  // Over the radii a cell spans: singular is expected where sigma_min is clearly below the
  // threshold at its centre, and refused where it is clearly above it all across the cell.
  const double inner = l1 - l2;
  const double outer = l1 + l2;
  int expectedSingular = 0;
  for (int row = 0; row < map.cells; ++row) {
    for (int column = 0; column < map.cells; ++column) {
      const double r = map.cellCentre(column, row).norm();
      if (r < inner + h || r > outer - h)
        continue;  // the cell straddles a border of the annulus
      double lowest = sigmaMinAt(r);
      for (double dr : {-0.75 * h, 0.75 * h})
        lowest = std::min(lowest, sigmaMinAt(std::clamp(r + dr, inner, outer)));
      const bool singular = map.singular[map.index(column, row)] != 0;
      if (sigmaMinAt(r) < 0.8 * threshold) {
        ++expectedSingular;
        EXPECT_TRUE(singular) << "r = " << r;
      } else if (lowest > 1.25 * threshold) {
        EXPECT_FALSE(singular) << "r = " << r;
      }
    }
  }
  EXPECT_GT(expectedSingular, 0);

  // Painted: a singular cell's centre is reddish (stripe or tint alike), a clear reachable
  // cell's stays white. The view is zoomed so that a cell spans many pixels.
  int shownSingular = -1;
  int shownClear = -1;
  for (int k = 0; k < map.cells * map.cells; ++k) {
    const Eigen::Vector2d centre = map.cellCentre(k % map.cells, k / map.cells);
    const double r = centre.norm();
    if (map.singular[k] && r > outer - 4.0 * h && r < outer - h)
      shownSingular = k;
    if (map.reachable[k] && !map.singular[k] && std::abs(r - 0.5 * (inner + outer)) < h)
      shownClear = k;
  }
  ASSERT_GE(shownSingular, 0);
  ASSERT_GE(shownClear, 0);
  for (int k : {shownSingular, shownClear}) {
    const Eigen::Vector2d centre = map.cellCentre(k % map.cells, k / map.cells);
    ViewTransform view;
    const QSize size(200, 200);
    view.fit(centre - Eigen::Vector2d::Constant(2.0 * h),
             centre + Eigen::Vector2d::Constant(2.0 * h), QSizeF(size));
    const QColor c =
        paintedOverlay(overlay(), view, size).pixelColor(view.toPixels(centre).toPoint());
    EXPECT_EQ(c.red() > c.blue() + 20, k == shownSingular) << c.name().toStdString();
    // The hover line's words: only the singular view is on, so a clear cell gets none.
    EXPECT_EQ(overlay().describe(centre).contains("near-singular"), k == shownSingular);
    EXPECT_EQ(overlay().describe(centre).isEmpty(), k == shownClear);
  }
  // The legend names the threshold.
  bool named = false;
  for (const WorkspaceLegendRow& row : overlay().legendRows())
    named = named || row.text.contains("0.05 m");
  EXPECT_TRUE(named);
}

TEST_F(WorkspaceViewTest, TurningTheViewsOffStopsDrawing) {
  ASSERT_EQ(window_.newScene("3R"), "");
  settle();
  const QImage before = window_.canvas()->grab().toImage();
  workspaceAction()->trigger();
  singularAction()->trigger();
  waitForMap();
  EXPECT_EQ(overlay().legendRows().size(), 2u);
  EXPECT_NE(window_.canvas()->grab().toImage(), before);
  workspaceAction()->trigger();
  singularAction()->trigger();
  EXPECT_FALSE(overlay().shown());
  EXPECT_TRUE(overlay().legendRows().empty());
  EXPECT_EQ(window_.canvas()->grab().toImage(), before) << "the canvas as it was";
  // Hidden, an arm edit computes nothing; shown again, the kept map is out of date.
  ASSERT_EQ(document().setArm(twoLinkArm(0.5, 0.2)), "");
  EXPECT_FALSE(overlay().computing());
  workspaceAction()->trigger();
  EXPECT_TRUE(overlay().computing());
  waitForMap();
  EXPECT_NEAR(overlay().map().reach, 0.7, 1e-6);
}

TEST_F(WorkspaceViewTest, AFreeSlideIsNamedInTheLegend) {
  ArmModel arm = prrArm();
  arm.joints[0].limits.reset();
  ASSERT_EQ(document().setArm(arm), "");
  workspaceAction()->trigger();
  waitForMap();
  ASSERT_EQ(overlay().legendRows().size(), 1u);
  EXPECT_TRUE(overlay().legendRows().front().text.contains("free slides"));
}

TEST_F(WorkspaceViewTest, WAndSToggleTheViewsFromTheKeyboard) {
  // Through Qt's shortcut map to the focused canvas of the active window, as a keyboard would;
  // a text field with focus keeps the letters.
  QApplication::setActiveWindow(&window_);
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
  ArmCanvas* canvas = window_.canvas();
  canvas->setFocus(Qt::OtherFocusReason);
  ASSERT_EQ(QApplication::focusWidget(), canvas);
  QTest::keyClick(canvas, Qt::Key_W);
  EXPECT_TRUE(overlay().showsReachable());
  EXPECT_TRUE(workspaceAction()->isChecked());
  QTest::keyClick(canvas, Qt::Key_S);
  EXPECT_TRUE(overlay().showsSingular());
  QTest::keyClick(canvas, Qt::Key_W);
  EXPECT_FALSE(overlay().showsReachable());
  EXPECT_TRUE(overlay().showsSingular());
  waitForMap();

  QLineEdit field(&window_);
  field.show();
  field.setFocus(Qt::OtherFocusReason);
  ASSERT_EQ(QApplication::focusWidget(), &field);
  QTest::keyClick(&field, Qt::Key_S);
  EXPECT_EQ(field.text(), "s");
  EXPECT_TRUE(overlay().showsSingular()) << "the letter went into the field, not the menu";
}

TEST(WorkspaceOverlayCells, FollowTheCanvasSize) {
  SceneDocument document;
  document.setRunning(false);
  ArmCanvas canvas(document);
  canvas.resize(640, 480);
  canvas.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&canvas));
  canvas.setShowWorkspace(true, false);
  const WorkspaceOverlay& overlay = canvas.workspace();
  // From the longer side: below 1000 px, below 1500 px, and larger.
  for (const auto& [size, cells] :
       {std::pair{QSize(640, 480), 256}, std::pair{QSize(1200, 700), 384},
        std::pair{QSize(1600, 900), 512}, std::pair{QSize(480, 960), 256}}) {
    canvas.resize(size);
    QTRY_COMPARE(canvas.size(), size);
    EXPECT_EQ(overlay.cells(), cells);
    QTRY_VERIFY_WITH_TIMEOUT(!overlay.computing(), kWorkerTimeoutMs);
    EXPECT_EQ(overlay.map().cells, cells) << "a map at the new size";
    EXPECT_EQ(overlay.reachableImage().width(), cells);
  }
}

TEST(WorkspaceViewClose, ClosingTheWindowDuringAComputationNeitherHangsNorCrashes) {
  for (int round = 0; round < 3; ++round) {
    auto window = std::make_unique<MainWindow>();
    window->setUnsavedChangesQuestion([](MainWindow&) { return QMessageBox::Discard; });
    window->resize(1600, 1000);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    window->document().setRunning(false);
    ASSERT_EQ(window->newScene("7R"), "");
    viewAction(*window, "viewWorkspace")->trigger();
    viewAction(*window, "viewSingularities")->trigger();
    ASSERT_TRUE(window->canvas()->workspace().computing());
    if (round == 1) {
      // Also with a second computation queued behind the cancelled one.
      ArmModel arm = window->document().model();
      arm.joints.back().length = 0.3;
      ASSERT_EQ(window->document().setArm(arm), "");
    }
    if (round == 2)
      QTest::qWait(5);  // let the worker get under way
    QElapsedTimer clock;
    clock.start();
    EXPECT_TRUE(window->close());
    window.reset();
    EXPECT_LT(clock.elapsed(), 5000) << "the worker stopped when cancelled";
  }
}

}  // namespace
}  // namespace redlab::gui
