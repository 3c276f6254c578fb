// The window's keyboard shortcuts, pressed as keys: the other widget tests trigger the menu
// actions directly, which would pass even if a key never reached its action (wrong context,
// an inactive window, a widget that swallows the key). Here every key goes through Qt's
// shortcut map to the focused widget of the shown, active window, and the document or the
// canvas is checked for the change the shortcut promises. A text field with focus must keep
// its keys: a student typing "1, 1" in a weight field must not start the run with the space.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QImage>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <memory>
#include <vector>

#include "canvas/arm_canvas.h"
#include "controls/number_field.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_menus.h"
#include "main_window.h"
#include "panels/run_controls.h"
#include "panels/solver_panel.h"

namespace redlab::gui {
namespace {

// A live target away from the default arm's end-effector, so that a live frame moves the arm.
const Eigen::Vector2d kAwayTarget{0.8, 0.45};

class ShortcutsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // F5 sets the application font; give the next test the font this one found.
    font_ = QApplication::font();
    window_ = std::make_unique<MainWindow>();
    window_->show();
    QApplication::setActiveWindow(window_.get());
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    // Settings are shared by the whole binary: an earlier test may have left presentation on.
    window_->setPresentation(false);
    // Keys are pressed one at a time and checked in between; the timer must not move the arm.
    document().setRunning(false);
    focusOn(&canvas());
  }
  void TearDown() override {
    window_.reset();
    QApplication::setFont(font_);
  }

  SceneDocument& document() { return window_->document(); }
  ArmCanvas& canvas() { return *window_->canvas(); }

  // Gives `widget` (or its focus proxy, as a spin box's line edit) the keyboard focus and fails
  // the test if the window did not give it.
  void focusOn(QWidget* widget) {
    widget->setFocus(Qt::OtherFocusReason);
    QWidget* expected = widget;
    while (expected->focusProxy() != nullptr)
      expected = expected->focusProxy();
    ASSERT_EQ(QApplication::focusWidget(), expected);
  }
  // A key pressed and released at the focused widget, as the keyboard would deliver it.
  void press(Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QWidget* focus = QApplication::focusWidget();
    ASSERT_NE(focus, nullptr);
    QTest::keyClick(focus, key, modifiers);
  }
  // The action called `text` of the menu called `menu` (texts with their & marks).
  QAction* menuAction(const QString& menu, const QString& text) const {
    for (QAction* entry : window_->menuBar()->actions())
      if (entry->text() == menu && entry->menu() != nullptr)
        for (QAction* action : entry->menu()->actions())
          if (action->text() == text)
            return action;
    return nullptr;
  }
  // Plans the default scene's run and leaves the cursor at `sample`, stopped.
  void planAndPlaceCursor(int sample) {
    ASSERT_TRUE(document().planTrajectory().isEmpty()) << document().statusMessage().toStdString();
    ASSERT_EQ(document().mode(), RunMode::Trajectory);
    ASSERT_TRUE(document().trajectory().has_value());
    ASSERT_GT(document().trajectory()->size(), sample + 1);
    document().setRunning(false);
    document().setCursor(sample);
    ASSERT_EQ(document().cursor(), sample);
  }
  // The solver panel's W_e field holding "1, 1" with focus and the text cursor at its end.
  QLineEdit* focusWeightsField() {
    QLineEdit* field = window_->solverPanel()->mainWeightsField();
    EXPECT_TRUE(field->isVisible());
    field->setText("1, 1");
    focusOn(field);
    field->setCursorPosition(field->text().size());
    return field;
  }

  // The run controls' N field (a number field) with focus, its text selected to be typed over.
  NumberField* focusIntervalsField() {
    NumberField* field = window_->runControls()->intervalsField();
    EXPECT_TRUE(field->isVisible());
    EXPECT_TRUE(field->isEnabled()) << "N takes entries in trajectory mode";
    focusOn(field);
    field->selectAll();
    return field;
  }

  QFont font_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ShortcutsTest, SpaceTogglesPlayAndPauseLive) {
  ASSERT_EQ(document().mode(), RunMode::Live);
  ASSERT_FALSE(document().running());
  press(Qt::Key_Space);
  EXPECT_TRUE(document().running());
  press(Qt::Key_Space);
  EXPECT_FALSE(document().running());
}

TEST_F(ShortcutsTest, SpaceTogglesPlayAndPauseInTrajectoryMode) {
  planAndPlaceCursor(10);
  focusOn(&canvas());
  press(Qt::Key_Space);
  EXPECT_TRUE(document().running());
  EXPECT_EQ(document().cursor(), 10) << "playing from the middle keeps the cursor";
  press(Qt::Key_Space);
  EXPECT_FALSE(document().running());
}

TEST_F(ShortcutsTest, RightAndLeftMoveTheCursorByOneSampleAndHomeRewinds) {
  planAndPlaceCursor(10);
  focusOn(&canvas());
  press(Qt::Key_Right);
  EXPECT_EQ(document().cursor(), 11);
  EXPECT_EQ(document().posture(), document().trajectory()->history.q().col(11).eval());
  press(Qt::Key_Left);
  press(Qt::Key_Left);
  EXPECT_EQ(document().cursor(), 9);
  press(Qt::Key_Home);
  EXPECT_EQ(document().cursor(), 0);
  EXPECT_EQ(document().posture(), document().trajectory()->history.q().col(0).eval());
  EXPECT_FALSE(document().running());
}

TEST_F(ShortcutsTest, RightTakesOneLiveStepAndHomeBringsBackTheInitialPosture) {
  const Eigen::VectorXd initial = document().posture();
  // A second document with the same default scene and target, stepped once by hand: the key
  // must have made exactly that one frame.
  SceneDocument twin;
  twin.setRunning(false);
  ASSERT_EQ(twin.posture(), initial);
  // The default target is where the arm already is; one away from it makes a frame move.
  ASSERT_TRUE(document().setTarget(kAwayTarget).isEmpty());
  ASSERT_TRUE(twin.setTarget(kAwayTarget).isEmpty());
  twin.step();
  ASSERT_NE(twin.posture(), initial) << "the default scene must move in one frame";
  press(Qt::Key_Right);
  EXPECT_EQ(document().posture(), twin.posture());
  press(Qt::Key_Right);
  press(Qt::Key_Right);
  ASSERT_NE(document().posture(), twin.posture());
  press(Qt::Key_Home);
  EXPECT_EQ(document().posture(), initial);
}

TEST_F(ShortcutsTest, PTogglesPoseMode) {
  QAction* pose = menuAction("&View", "&Pose mode (drag links)");
  ASSERT_NE(pose, nullptr);
  ASSERT_FALSE(canvas().poseMode());
  press(Qt::Key_P);
  EXPECT_TRUE(pose->isChecked());
  EXPECT_TRUE(canvas().poseMode());
  press(Qt::Key_P);
  EXPECT_FALSE(pose->isChecked());
  EXPECT_FALSE(canvas().poseMode());
}

TEST_F(ShortcutsTest, MAndNToggleTheOverlaysOnTheCanvas) {
  QAction* ellipse = menuAction("&View", "&Manipulability ellipse");
  QAction* nullSpace = menuAction("&View", "&Null-space direction");
  ASSERT_NE(ellipse, nullptr);
  ASSERT_NE(nullSpace, nullptr);
  const QImage plain = canvas().grab().toImage();
  press(Qt::Key_M);
  EXPECT_TRUE(ellipse->isChecked());
  const QImage withEllipse = canvas().grab().toImage();
  EXPECT_NE(withEllipse, plain);
  press(Qt::Key_M);
  EXPECT_FALSE(ellipse->isChecked());
  EXPECT_EQ(canvas().grab().toImage(), plain);
  press(Qt::Key_N);
  EXPECT_TRUE(nullSpace->isChecked());
  const QImage withNullSpace = canvas().grab().toImage();
  EXPECT_NE(withNullSpace, plain);
  EXPECT_NE(withNullSpace, withEllipse);
  press(Qt::Key_N);
  EXPECT_FALSE(nullSpace->isChecked());
  EXPECT_EQ(canvas().grab().toImage(), plain);
}

TEST_F(ShortcutsTest, FFitsTheSceneAgainAfterAZoomOut) {
  canvas().fitToScene();
  const double fittedScale = canvas().view().scale();
  const QPointF fittedOrigin = canvas().view().origin();
  // Zoom out with the wheel at a corner, away from any obstacle (there the wheel resizes it).
  const QPoint corner(5, 5);
  ASSERT_EQ(canvas().handleAt(corner).kind, CanvasHandle::Kind::None);
  QWheelEvent wheel(corner, canvas().mapToGlobal(corner), QPoint(), QPoint(0, -3 * 120),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&canvas(), &wheel);
  ASSERT_LT(canvas().view().scale(), fittedScale);
  press(Qt::Key_F);
  EXPECT_EQ(canvas().view().scale(), fittedScale);
  EXPECT_EQ(canvas().view().origin(), fittedOrigin);
}

TEST_F(ShortcutsTest, F5TogglesPresentationModeAndBack) {
  QAction* presentation = window_->findChild<QAction*>("view-presentation");
  ASSERT_NE(presentation, nullptr);
  ASSERT_FALSE(presentation->isChecked());
  QTest::qWait(20);  // the docks balanced for the window's size (a posted call), as on screen
  const QImage normalCanvas = canvas().grab().toImage();
  const QSize normalCanvasSize = canvas().size();
  const double normalSize = font_.pointSizeF();
  ASSERT_GT(normalSize, 0.0);
  ASSERT_LT(normalSize, 15.0) << "the presentation size must be larger than the desktop's";
  press(Qt::Key_F5);
  QTest::qWait(20);  // full screen: the window system's resize arrives as an event
  EXPECT_TRUE(presentation->isChecked());
  EXPECT_EQ(QApplication::font().pointSizeF(), 15.0);
  EXPECT_EQ(window_->solverPanel()->font().pointSizeF(), 15.0);
  EXPECT_NE(canvas().grab().toImage(), normalCanvas);
  // Off again: the font the desktop gave the app, not some fixed size.
  press(Qt::Key_F5);
  QTest::qWait(20);
  EXPECT_FALSE(presentation->isChecked());
  EXPECT_EQ(QApplication::font().toString().toStdString(), font_.toString().toStdString());
  EXPECT_EQ(window_->solverPanel()->font().pointSizeF(), normalSize);
  // At the same size: after full screen on the offscreen screen (smaller than the window's
  // minimum) the docks may differ by a few pixels; presenter_test checks the geometry.
  canvas().resize(normalCanvasSize);
  EXPECT_EQ(canvas().grab().toImage(), normalCanvas);
}

TEST_F(ShortcutsTest, CtrlZUndoesAnObstacleMoveAndCtrlYOrCtrlShiftZRedoesIt) {
  const Eigen::Vector2d before = document().obstacles().at(0).centre;
  const Eigen::Vector2d after = before + Eigen::Vector2d(0.1, -0.05);
  ASSERT_TRUE(document().moveObstacle(0, after).isEmpty());
  ASSERT_EQ(window_->undo().stack().undoText(), "Move obstacle");
  press(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(document().obstacles().at(0).centre, before);
  press(Qt::Key_Y, Qt::ControlModifier);
  EXPECT_EQ(document().obstacles().at(0).centre, after);
  press(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(document().obstacles().at(0).centre, before);
  press(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(document().obstacles().at(0).centre, after);
}

TEST_F(ShortcutsTest, CtrlPPlansTheRunFromTheLivePosture) {
  ASSERT_TRUE(document().setTarget(kAwayTarget).isEmpty());
  const Eigen::VectorXd start = document().posture();
  ASSERT_FALSE(document().trajectory().has_value());
  press(Qt::Key_P, Qt::ControlModifier);
  ASSERT_EQ(document().mode(), RunMode::Trajectory);
  ASSERT_TRUE(document().trajectory().has_value());
  EXPECT_EQ(document().cursor(), 0);
  EXPECT_EQ(document().trajectory()->history.q().col(0).eval(), start);
  EXPECT_FALSE(canvas().poseMode()) << "Ctrl+P is not P";
}

TEST_F(ShortcutsTest, CtrlSWritesTheEditToTheCurrentFile) {
  QTemporaryDir files;
  ASSERT_TRUE(files.isValid());
  const QString path = files.filePath("scene.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  const Eigen::Vector2d moved = document().obstacles().at(0).centre + Eigen::Vector2d(0.1, -0.05);
  ASSERT_TRUE(document().moveObstacle(0, moved).isEmpty());
  ASSERT_TRUE(window_->isWindowModified());
  press(Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_TRUE(window_->undo().stack().isClean());
  const Scenario saved = readScenario(path);
  ASSERT_EQ(saved.obstacles.size(), document().obstacles().size());
  EXPECT_LT((saved.obstacles[0].centre - moved).norm(), 1e-12);
}

TEST_F(ShortcutsTest, ALineEditKeepsSpaceArrowsAndHomeLive) {
  const Eigen::VectorXd initial = document().posture();
  ASSERT_TRUE(document().setTarget(kAwayTarget).isEmpty());
  press(Qt::Key_Right);
  press(Qt::Key_Right);  // a live posture away from the initial one, which Home would restore
  const Eigen::VectorXd posture = document().posture();
  ASSERT_NE(posture, initial);
  QLineEdit* field = focusWeightsField();
  press(Qt::Key_Space);
  EXPECT_EQ(field->text(), "1, 1 ");
  EXPECT_FALSE(document().running());
  press(Qt::Key_Left);
  press(Qt::Key_Left);
  EXPECT_EQ(field->cursorPosition(), 3);
  press(Qt::Key_Right);
  EXPECT_EQ(field->cursorPosition(), 4);
  press(Qt::Key_Home);
  EXPECT_EQ(field->cursorPosition(), 0);
  EXPECT_EQ(document().posture(), posture) << "no live step and no reset";
  EXPECT_FALSE(document().running());
}

TEST_F(ShortcutsTest, ALineEditKeepsSpaceArrowsAndHomeInTrajectoryMode) {
  planAndPlaceCursor(10);
  QLineEdit* field = focusWeightsField();
  press(Qt::Key_Space);
  EXPECT_EQ(field->text(), "1, 1 ");
  press(Qt::Key_Left);
  EXPECT_EQ(field->cursorPosition(), 4);
  press(Qt::Key_Right);
  press(Qt::Key_Right);  // already at the end: the text cursor stays, so must the run's
  EXPECT_EQ(field->cursorPosition(), 5);
  press(Qt::Key_Home);
  EXPECT_EQ(field->cursorPosition(), 0);
  EXPECT_EQ(document().cursor(), 10);
  EXPECT_FALSE(document().running());
}

TEST_F(ShortcutsTest, LettersAndCtrlZTypedInALineEditStayInTheField) {
  QAction* pose = menuAction("&View", "&Pose mode (drag links)");
  QAction* ellipse = menuAction("&View", "&Manipulability ellipse");
  QAction* nullSpace = menuAction("&View", "&Null-space direction");
  ASSERT_NE(pose, nullptr);
  ASSERT_NE(ellipse, nullptr);
  ASSERT_NE(nullSpace, nullptr);
  const Eigen::Vector2d before = document().obstacles().at(0).centre;
  const Eigen::Vector2d after = before + Eigen::Vector2d(0.1, -0.05);
  ASSERT_TRUE(document().moveObstacle(0, after).isEmpty());
  QLineEdit* field = focusWeightsField();
  canvas().fitToScene();
  const double scale = canvas().view().scale();
  QTest::keyClicks(field, "pmnf");
  EXPECT_EQ(field->text(), "1, 1pmnf");
  EXPECT_FALSE(pose->isChecked());
  EXPECT_FALSE(ellipse->isChecked());
  EXPECT_FALSE(nullSpace->isChecked());
  EXPECT_EQ(canvas().view().scale(), scale);
  // Ctrl+Z is the field's own undo of the typing, not the scene's.
  press(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(field->text(), "1, 1");
  EXPECT_EQ(document().obstacles().at(0).centre, after);
}

TEST_F(ShortcutsTest, ASpinBoxKeepsArrowsAndHome) {
  planAndPlaceCursor(10);
  QLineEdit* intervals = window_->runControls()->intervalsField();
  ASSERT_TRUE(intervals->isVisible());
  QLineEdit* text = intervals;  // a number field is its own line edit
  focusOn(intervals);
  text->setCursorPosition(text->text().size());
  const int end = text->cursorPosition();
  ASSERT_GT(end, 1);
  press(Qt::Key_Left);
  EXPECT_EQ(text->cursorPosition(), end - 1);
  press(Qt::Key_Home);
  EXPECT_EQ(text->cursorPosition(), 0);
  press(Qt::Key_Right);
  EXPECT_EQ(text->cursorPosition(), 1);
  EXPECT_EQ(document().cursor(), 10);
}

// ---- One keyboard map: modes, methods, long steps, End, Enter and Esc in fields ----------

TEST_F(ShortcutsTest, CtrlOneTwoThreeSwitchTheModeAsTheButtonsDo) {
  RunControls& controls = *window_->runControls();
  ASSERT_EQ(document().mode(), RunMode::Live);
  press(Qt::Key_2, Qt::ControlModifier);
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_TRUE(document().trajectory().has_value()) << "trajectory mode plans the run";
  EXPECT_TRUE(controls.modeButton(RunMode::Trajectory)->isChecked());
  EXPECT_TRUE(window_->findChild<QAction*>("run-trajectory")->isChecked());
  press(Qt::Key_3, Qt::ControlModifier);
  EXPECT_EQ(document().mode(), RunMode::Rates);
  EXPECT_TRUE(controls.modeButton(RunMode::Rates)->isChecked());
  EXPECT_TRUE(window_->findChild<QAction*>("run-rates")->isChecked());
  press(Qt::Key_1, Qt::ControlModifier);
  EXPECT_EQ(document().mode(), RunMode::Live);
  EXPECT_TRUE(window_->findChild<QAction*>("run-live")->isChecked());
  // A mode set elsewhere (the button) shows in the menu too: one truth, the document's.
  QTest::mouseClick(controls.modeButton(RunMode::Rates), Qt::LeftButton);
  ASSERT_EQ(document().mode(), RunMode::Rates);
  EXPECT_TRUE(window_->findChild<QAction*>("run-rates")->isChecked());
  EXPECT_TRUE(controls.modeButton(RunMode::Live)
                  ->toolTip()
                  .contains(QKeySequence(Qt::CTRL + Qt::Key_1).toString(QKeySequence::NativeText)));
}

TEST_F(ShortcutsTest, CtrlBracketsWalkTheSolverPanelsMethodsInItsOrder) {
  const QComboBox& methods = *window_->solverPanel()->methodBox();
  const int count = methods.count();
  ASSERT_GE(count, 3);
  const auto shown = [&] {
    return methods.findData(static_cast<int>(document().settings().method));
  };
  const int start = shown();
  ASSERT_GE(start, 0);
  press(Qt::Key_BracketRight, Qt::ControlModifier);
  EXPECT_EQ(shown(), (start + 1) % count);
  EXPECT_EQ(methods.currentIndex(), shown()) << "the panel shows the method the keys chose";
  press(Qt::Key_BracketLeft, Qt::ControlModifier);
  EXPECT_EQ(shown(), start);
  press(Qt::Key_BracketLeft, Qt::ControlModifier);
  EXPECT_EQ(shown(), (start + count - 1) % count) << "before the first comes the last";
  // All the way round, visiting every entry of the panel's list once.
  std::vector<bool> visited(count, false);
  for (int k = 0; k < count; ++k) {
    press(Qt::Key_BracketRight, Qt::ControlModifier);
    visited[shown()] = true;
  }
  EXPECT_EQ(std::count(visited.begin(), visited.end(), true), count);
  EXPECT_EQ(shown(), (start + count - 1) % count);
}

TEST_F(ShortcutsTest, ShiftArrowsStepTenAndEndJumpsToTheLastSample) {
  planAndPlaceCursor(20);
  const int last = document().trajectory()->size() - 1;
  ASSERT_GT(last, 20 + MainMenus::kLongStep);
  press(Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_EQ(document().cursor(), 20 + MainMenus::kLongStep);
  press(Qt::Key_Left, Qt::ShiftModifier);
  press(Qt::Key_Left, Qt::ShiftModifier);
  EXPECT_EQ(document().cursor(), 20 - MainMenus::kLongStep);
  press(Qt::Key_Left);
  EXPECT_EQ(document().cursor(), 20 - MainMenus::kLongStep - 1) << "Left stays one Δt";
  press(Qt::Key_End);
  EXPECT_EQ(document().cursor(), last);
  EXPECT_EQ(document().posture(), document().trajectory()->history.q().col(last).eval());
  press(Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_EQ(document().cursor(), last) << "the run's end stops the step";
  press(Qt::Key_Home);
  EXPECT_EQ(document().cursor(), 0);
}

TEST_F(ShortcutsTest, ShiftRightTakesTenLiveStepsAndEndLeavesALiveRunAlone) {
  SceneDocument twin;
  twin.setRunning(false);
  ASSERT_TRUE(document().setTarget(kAwayTarget).isEmpty());
  ASSERT_TRUE(twin.setTarget(kAwayTarget).isEmpty());
  for (int k = 0; k < MainMenus::kLongStep; ++k)
    twin.step();
  press(Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_EQ(document().posture(), twin.posture());
  press(Qt::Key_End);
  EXPECT_EQ(document().mode(), RunMode::Live);
  EXPECT_EQ(document().posture(), twin.posture());
}

TEST_F(ShortcutsTest, EnterInANumberFieldAppliesItAndSpaceThenPlays) {
  planAndPlaceCursor(0);
  NumberField* field = focusIntervalsField();
  const int intervals = document().scenario().plan.intervals;
  const int typed = intervals / 2;
  QTest::keyClicks(field, QString::number(typed));
  press(Qt::Key_Return);
  QApplication::processEvents();  // the focus goes home after the field applied the entry
  EXPECT_EQ(document().scenario().plan.intervals, typed);
  EXPECT_EQ(QApplication::focusWidget(), &canvas());
  press(Qt::Key_Space);
  EXPECT_TRUE(document().running()) << "Space plays once the field gave the keys back";
  EXPECT_EQ(field->text(), QString::number(typed)) << "and types nothing into the field";
  press(Qt::Key_Space);
  EXPECT_FALSE(document().running());
}

TEST_F(ShortcutsTest, EnterInAListFieldAppliesItAndGivesTheKeysBack) {
  QLineEdit* field = focusWeightsField();
  field->selectAll();
  QTest::keyClicks(field, "2, 3");
  press(Qt::Key_Return);
  QApplication::processEvents();
  EXPECT_EQ(document().settings().mainWeights, Eigen::Vector2d(2, 3).eval());
  EXPECT_EQ(QApplication::focusWidget(), &canvas());
}

TEST_F(ShortcutsTest, EnterOnARefusedEntryKeepsTheFieldToCorrectIt) {
  planAndPlaceCursor(0);
  NumberField* field = focusIntervalsField();
  const int intervals = document().scenario().plan.intervals;
  QTest::keyClicks(field, "abc");
  press(Qt::Key_Return);
  QApplication::processEvents();
  EXPECT_TRUE(field->showsRefusedEntry());
  EXPECT_EQ(QApplication::focusWidget(), field);
  EXPECT_EQ(document().scenario().plan.intervals, intervals);
}

TEST_F(ShortcutsTest, EscInANumberFieldDropsTheEntryAndGivesTheKeysBack) {
  planAndPlaceCursor(0);
  NumberField* field = focusIntervalsField();
  const QString shown = field->text();
  const int intervals = document().scenario().plan.intervals;
  QTest::keyClicks(field, QString::number(intervals + 7));
  ASSERT_NE(field->text(), shown);
  press(Qt::Key_Escape);
  EXPECT_EQ(field->text(), shown);
  EXPECT_EQ(document().scenario().plan.intervals, intervals) << "leaving did not apply it";
  EXPECT_EQ(QApplication::focusWidget(), &canvas());
  press(Qt::Key_Right);
  EXPECT_EQ(document().cursor(), 1) << "Right steps the run again";
}

TEST_F(ShortcutsTest, EscInAListFieldBringsBackTheWeightsInEffect) {
  const Eigen::VectorXd weights = document().settings().mainWeights;
  QLineEdit* field = window_->solverPanel()->mainWeightsField();
  focusOn(field);
  const QString shown = field->text();
  field->selectAll();
  QTest::keyClicks(field, "5, 5");
  press(Qt::Key_Escape);
  EXPECT_EQ(field->text(), shown);
  EXPECT_EQ(document().settings().mainWeights, weights);
  EXPECT_EQ(QApplication::focusWidget(), &canvas());
}

TEST_F(ShortcutsTest, EscCancelsADrawingBeforeItLeavesPresentation) {
  QAction* presentation = window_->findChild<QAction*>("view-presentation");
  QAction* draw = window_->findChild<QAction*>("path-draw");
  ASSERT_NE(presentation, nullptr);
  ASSERT_NE(draw, nullptr);
  presentation->setChecked(true);
  draw->trigger();
  ASSERT_TRUE(canvas().drawingPath());
  press(Qt::Key_Escape);
  EXPECT_FALSE(canvas().drawingPath());
  EXPECT_TRUE(presentation->isChecked()) << "one Esc, one thing undone";
  // A field next: Esc leaves it, and only the Esc after that leaves presentation.
  focusOn(window_->solverPanel()->mainWeightsField());
  press(Qt::Key_Escape);
  EXPECT_EQ(QApplication::focusWidget(), &canvas());
  EXPECT_TRUE(presentation->isChecked());
  press(Qt::Key_Escape);
  EXPECT_FALSE(presentation->isChecked());
}

TEST_F(ShortcutsTest, PAndSpaceTypedInANumberFieldNeitherPoseNorPlay) {
  planAndPlaceCursor(0);
  QAction* pose = menuAction("&View", "&Pose mode (drag links)");
  ASSERT_NE(pose, nullptr);
  NumberField* field = focusIntervalsField();
  QTest::keyClicks(field, "1p 2");
  EXPECT_EQ(field->text(), "1p 2");
  EXPECT_FALSE(pose->isChecked());
  EXPECT_FALSE(canvas().poseMode());
  EXPECT_FALSE(document().running());
  press(Qt::Key_End);
  EXPECT_EQ(document().cursor(), 0) << "End moves the text cursor, not the run's";
  press(Qt::Key_Left, Qt::ShiftModifier);
  EXPECT_EQ(field->selectedText(), "2");
  EXPECT_EQ(document().cursor(), 0);
}

TEST_F(ShortcutsTest, TabReachesTheModeButtonsAndSpacePressesTheOneWithFocus) {
  planAndPlaceCursor(0);
  RunControls& controls = *window_->runControls();
  QToolButton* live = controls.modeButton(RunMode::Live);
  QToolButton* rates = controls.modeButton(RunMode::Rates);
  std::vector<QWidget*> reached;
  for (int k = 0; k < 200 && reached.size() < 3; ++k) {
    press(Qt::Key_Tab);
    QWidget* focus = QApplication::focusWidget();
    for (RunMode mode : {RunMode::Live, RunMode::Trajectory, RunMode::Rates})
      if (focus == controls.modeButton(mode) &&
          std::find(reached.begin(), reached.end(), focus) == reached.end())
        reached.push_back(focus);
  }
  EXPECT_EQ(reached.size(), 3u) << "Live, Trajectory and Rates are each in the tab order";
  auto* scroll = qobject_cast<QScrollArea*>(window_->solverPanel()->parentWidget()->parentWidget());
  ASSERT_NE(scroll, nullptr);
  EXPECT_EQ(scroll->focusPolicy(), Qt::NoFocus)
      << "no tab stop that fills its page, where no ring could show";
  focusOn(rates);
  press(Qt::Key_Space);
  EXPECT_EQ(document().mode(), RunMode::Rates) << "Space on a button presses it";
  EXPECT_FALSE(document().running());
  focusOn(live);
  press(Qt::Key_Space);
  EXPECT_EQ(document().mode(), RunMode::Live);
}

}  // namespace
}  // namespace redlab::gui
