// The whole window, driven like a user: mouse drags on the canvas, clicks and typing in the
// panels, checked through the scene document and against the core.
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QTest>

#include "canvas/arm_canvas.h"
#include "canvas_drag.h"
#include "controls/number_field.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "panels/run_controls.h"
#include "panels/solver_panel.h"
#include "panels/status_readout.h"
#include "redlab/kinematics/kinematics.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

class MainWindowTest : public test::WindowTest {
 protected:
  ArmCanvas& canvas() { return *window_.canvas(); }
  void runFrames(int frames) {
    for (int k = 0; k < frames; ++k)
      document().step();
  }
  void drag(const QPointF& from, const QPointF& to) { test::dragOnWidget(canvas(), from, to); }
};

TEST_F(MainWindowTest, DraggingTheTargetMakesTheEndEffectorFollow) {
  ASSERT_TRUE(document().setTaskEnabled(SceneTask::Obstacles, false).isEmpty());
  const Eigen::Vector2d before = document().target().head<2>();
  const QPointF grab = canvas().targetPixel();
  ASSERT_EQ(canvas().handleAt(grab).kind, CanvasHandle::Kind::Target);
  drag(grab, grab + QPointF(-70, 50));
  const Eigen::Vector2d after = document().target().head<2>();
  const Eigen::Vector2d expected =
      before + Eigen::Vector2d(-70, -50) / canvas().view().scale();  // pixels have y down
  EXPECT_LT((after - expected).norm(), 2.0 / canvas().view().scale());
  runFrames(300);
  EXPECT_LT((document().endEffector().head<2>() - after).norm(), 1e-3);
}

TEST_F(MainWindowTest, TheHoverLineFollowsADraggedTarget) {
  QString lastText;
  QObject::connect(&canvas(), &ArmCanvas::hoverTextChanged,
                   [&lastText](const QString& text) { lastText = text; });
  const QPointF grab = canvas().targetPixel();
  drag(grab, grab + QPointF(60, 40));
  // The line names where the target went, not where the press started.
  const QString expected = QString("target x^d = (%1, %2) m")
                               .arg(document().target()[0], 0, 'f', 4)
                               .arg(document().target()[1], 0, 'f', 4);
  EXPECT_TRUE(lastText.contains(expected)) << lastText.toStdString();
}

TEST_F(MainWindowTest, ObstacleDraggedOntoALinkIsReportedAsContact) {
  QCheckBox* avoidance = window_.solverPanel()->taskBox(SceneTask::Obstacles);
  ASSERT_TRUE(avoidance->isChecked());
  QTest::mouseClick(avoidance, Qt::LeftButton, Qt::NoModifier, QPoint(8, avoidance->height() / 2));
  ASSERT_FALSE(document().taskEnabled(SceneTask::Obstacles));
  const QPointF middle = 0.5 * (canvas().jointPixel(1) + canvas().jointPixel(2));
  drag(canvas().obstaclePixel(0), middle);
  EXPECT_TRUE(document().collisions().anyOverlap);
  window_.readout()->refresh();
  EXPECT_TRUE(window_.readout()->text().contains("contact"));
}

TEST_F(MainWindowTest, ChoosingAMethodInThePanelChangesTheDocument) {
  QComboBox* methods = window_.solverPanel()->methodBox();
  const int dls = methods->findData(static_cast<int>(Method::DampedLeastSquares));
  methods->setFocus();
  // Walk the list with the keyboard, as a user would, until damped least squares is chosen.
  while (methods->currentIndex() != dls)
    QTest::keyClick(methods, methods->currentIndex() < dls ? Qt::Key_Down : Qt::Key_Up);
  EXPECT_EQ(document().settings().method, Method::DampedLeastSquares);
  EXPECT_TRUE(window_.solverPanel()->lambdaField()->isVisible());
  EXPECT_FALSE(window_.solverPanel()->mainWeightsField()->isVisible());
}

TEST_F(MainWindowTest, InvalidTypedParametersAreRefusedInTheField) {
  SolverPanel& panel = *window_.solverPanel();
  // W_e of configuration control: letters are refused with a message; the document keeps 1, 1.
  QLineEdit* weights = panel.mainWeightsField();
  weights->setFocus();
  weights->selectAll();
  QTest::keyClicks(weights, "1, abc");
  QTest::keyClick(weights, Qt::Key_Return);
  EXPECT_TRUE(panel.message().contains("W_e")) << panel.message().toStdString();
  EXPECT_EQ(document().settings().mainWeights, Eigen::Vector2d::Ones().eval());
  // A negative entry too.
  weights->selectAll();
  QTest::keyClicks(weights, "1, -2");
  QTest::keyClick(weights, Qt::Key_Return);
  EXPECT_TRUE(panel.message().contains("> 0")) << panel.message().toStdString();
  // A valid list is taken and clears the message.
  weights->selectAll();
  QTest::keyClicks(weights, "3, 3");
  QTest::keyClick(weights, Qt::Key_Return);
  EXPECT_TRUE(panel.message().isEmpty());
  EXPECT_EQ(document().settings().mainWeights, Eigen::Vector2d(3, 3).eval());

  // lambda: a negative entry is refused in the field, which names the range; the document
  // keeps its lambda.
  ASSERT_TRUE(document().setMethod(Method::DampedLeastSquares).isEmpty());
  NumberField* lambda = panel.lambdaField();
  lambda->setFocus();
  lambda->selectAll();
  QTest::keyClicks(lambda, "-5");
  QTest::keyClick(lambda, Qt::Key_Return);
  EXPECT_GE(document().settings().lambda, 0.0);
  EXPECT_GE(lambda->value(), 0.0);
  EXPECT_TRUE(panel.message().contains("≥ 0")) << panel.message().toStdString();
}

TEST_F(MainWindowTest, Example29PlannedAndPlayedEndsAtTheCorePosture) {
  window_.openScenario(":/scenarios/example-2.9.json");
  ASSERT_FALSE(document().statusIsError()) << document().statusMessage().toStdString();
  QTest::mouseClick(window_.runControls()->planButton(), Qt::LeftButton);
  ASSERT_EQ(document().mode(), RunMode::Trajectory);
  // Play to the end: the timer's calls, made directly.
  int frames = 0;
  while (document().cursor() < document().trajectory()->size() - 1 && frames++ < 10000)
    document().step();
  const Scenario scenario = readScenario(":/scenarios/example-2.9.json");
  const Eigen::VectorXd core = runTrajectory(scenario).finalPosture();
  EXPECT_LT((document().posture() - core).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(document().posture()[2], -0.4254, 5e-5);
  // Scrubbing the timeline moves the cursor.
  window_.runControls()->timeline()->setValue(250);
  EXPECT_EQ(document().cursor(), 250);
}

TEST_F(MainWindowTest, PoseModeDragSetsThePostureByForwardKinematics) {
  canvas().setPoseMode(true);
  const QPointF from = 0.5 * (canvas().jointPixel(2) + canvas().jointPixel(3));
  ASSERT_EQ(canvas().handleAt(from).kind, CanvasHandle::Kind::Link);
  // Swing link 3 so that it points straight up from joint 3.
  const QPointF joint = canvas().jointPixel(2);
  drag(from, joint + QPointF(0, -80));
  const Eigen::Matrix2Xd points = framePoints(document().model(), document().posture());
  const Eigen::Vector2d link = points.col(3) - points.col(2);
  EXPECT_NEAR(std::atan2(link.y(), link.x()), 1.5707963, 0.02);
}

TEST_F(MainWindowTest, APoseDragHoldsItsJointAgainstTheLiveLoopAndStopsAtTheLimit) {
  // The live loop once moved the joint under the cursor.
  canvas().setPoseMode(true);
  ASSERT_TRUE(document().setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  const QPoint from = (0.5 * (canvas().jointPixel(1) + canvas().jointPixel(2))).toPoint();
  ASSERT_EQ(canvas().handleAt(from), (CanvasHandle{CanvasHandle::Kind::Link, 1}));
  QTest::mousePress(&canvas(), Qt::LeftButton, Qt::NoModifier, from);
  EXPECT_EQ(document().session().heldJoint(), 1);
  const double held = document().session().livePosture()[1];
  runFrames(30);
  EXPECT_EQ(document().session().livePosture()[1], held) << "only the drag moves it";
  // Swing link 2 to point left, past q_max = pi/2: the drag stops at the limit.
  const QPoint left = (canvas().jointPixel(1) + QPointF(-80, -10)).toPoint();
  QMouseEvent move(QEvent::MouseMove, left, canvas().mapToGlobal(left), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&canvas(), &move);
  runFrames(30);
  EXPECT_DOUBLE_EQ(document().session().livePosture()[1], 1.5707963267948966);
  QTest::mouseRelease(&canvas(), Qt::LeftButton, Qt::NoModifier, left);
  EXPECT_EQ(document().session().heldJoint(), -1) << "the release lets go";
  EXPECT_EQ(jointsOutsideLimits(document().model(), document().session().livePosture()), 0);
}

TEST_F(MainWindowTest, DraggingABufferHandleChangesTheJointLimits) {
  const JointLimits before = *document().model().joints[1].limits;
  // Find the upper buffer handle of joint 2 by scanning the canvas for it.
  QPointF handle;
  bool found = false;
  for (int y = 0; y < canvas().height() && !found; y += 2)
    for (int x = 0; x < canvas().width() && !found; x += 2) {
      const CanvasHandle h = canvas().handleAt(QPointF(x, y));
      if (h.kind == CanvasHandle::Kind::BufferUpper && h.index == 1) {
        handle = QPointF(x, y);
        found = true;
      }
    }
  ASSERT_TRUE(found);
  // Drag it toward the middle of the range: the buffer grows, the limits stay.
  const QPointF centre = canvas().jointPixel(1);
  drag(handle, centre + 0.7 * (handle - centre) + QPointF(20, 20));
  const JointLimits after = *document().model().joints[1].limits;
  EXPECT_DOUBLE_EQ(after.upper, before.upper);
  EXPECT_DOUBLE_EQ(after.lower, before.lower);
  EXPECT_NE(after.buffer, before.buffer);
}

TEST_F(MainWindowTest, VelocityExampleShowsTheBooksRatesAndFollowsTheDraggedArrow) {
  window_.openScenario(":/scenarios/example-2.2a.json");
  ASSERT_EQ(document().mode(), RunMode::Rates);
  const Eigen::VectorXd posture = document().posture();
  const Eigen::VectorXd rates = document().lastStep().jointRates;
  ASSERT_EQ(rates.size(), 3);
  // Eq. 2.25.
  EXPECT_NEAR(rates[0], 0.4466, 5e-5);
  EXPECT_NEAR(rates[1], 0.0319, 5e-5);
  EXPECT_NEAR(rates[2], -0.1511, 5e-5);
  // Halve the arrow by dragging its tip halfway back to the end-effector: the pseudo-inverse
  // is linear in x-dot, so every rate halves, and the arm has not moved.
  const QPointF tip = canvas().taskRatePixel();
  ASSERT_EQ(canvas().handleAt(tip).kind, CanvasHandle::Kind::TaskRate);
  const QPointF tool = canvas().view().toPixels(document().endEffector().head<2>());
  drag(tip, 0.5 * (tip + tool));
  const double ratio = document().taskRate()[0] / 0.5;
  EXPECT_NEAR(ratio, 0.5, 0.02);
  EXPECT_NEAR(document().taskRate()[1], 0.0, 0.01);
  const Eigen::VectorXd expected = (ratio * rates).eval();
  const Eigen::VectorXd now = document().lastStep().jointRates;
  EXPECT_LT((now - expected).cwiseAbs().maxCoeff(),
            2.0 * std::abs(document().taskRate()[1]) + 1e-9);
  EXPECT_EQ(document().posture(), posture);
  runFrames(10);
  EXPECT_EQ(document().posture(), posture) << "rates mode never integrates";
}

TEST_F(MainWindowTest, SingularPostureRowRankFailureIsShownAndPinvRecovers) {
  window_.openScenario(":/scenarios/example-2.2b.json");
  ASSERT_EQ(document().mode(), RunMode::Rates);
  EXPECT_TRUE(document().statusIsError());
  EXPECT_TRUE(document().statusMessage().contains("singular"))
      << document().statusMessage().toStdString();
  EXPECT_TRUE(document().lastStep().jointRates.allFinite());
  ASSERT_TRUE(document().setMethod(Method::PseudoInverse).isEmpty());
  EXPECT_FALSE(document().statusIsError());
  EXPECT_NEAR(document().lastStep().jointRates[0], 0.2222, 5e-5);  // Eq. 2.32
}

TEST_F(MainWindowTest, ManipulabilityAndNullSpaceOverlaysAreDrawn) {
  const QImage plain = canvas().grab().toImage();
  canvas().setShowManipulability(true);
  const QImage ellipse = canvas().grab().toImage();
  canvas().setShowManipulability(false);
  canvas().setShowNullSpace(true);
  const QImage nullSpace = canvas().grab().toImage();
  EXPECT_NE(plain, ellipse);
  EXPECT_NE(plain, nullSpace);
  EXPECT_NE(ellipse, nullSpace);
}

TEST_F(MainWindowTest, PresentationModeStillFitsAProjectorScreen) {
  // 1280 px is a common projector width. The large text must not push the window wider: the
  // run controls fold their plan fields into a second row instead.
  window_.setPresentation(false);
  window_.resize(1280, 800);
  QApplication::processEvents();
  RunControls& controls = *window_.runControls();
  window_.setPresentation(true);
  QApplication::processEvents();
  EXPECT_TRUE(controls.twoRows());
  EXPECT_LE(window_.minimumSizeHint().width(), 1280);
  EXPECT_LE(window_.width(), 1280);
  // Every plan field is still on screen, inside the controls.
  for (QWidget* field : {static_cast<QWidget*>(controls.planButton()),
                         static_cast<QWidget*>(controls.intervalsField())}) {
    const QRect inControls(field->mapTo(&controls, QPoint(0, 0)), field->size());
    EXPECT_TRUE(controls.rect().contains(inControls));
  }
  window_.setPresentation(false);
  // A wide window has room for one row again.
  window_.resize(2400, 900);
  QApplication::processEvents();
  EXPECT_FALSE(controls.twoRows());
}

}  // namespace
}  // namespace redlab::gui
