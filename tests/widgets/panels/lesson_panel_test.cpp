// The Lesson tab in the whole window: it comes to the front with a scene that has a lesson,
// Next, Back and the presenter's Page Down and Page Up walk the steps (also from a number
// field), a step shows its mode, time, method and view, "Back to this step" brings the step
// back after the user left it, and walking adds nothing to the undo history. An exercise step
// keeps q-dot off the canvas and out of the matrices until the student has tried it.
#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "canvas/arm_canvas.h"
#include "controls/number_field.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/exercise_box.h"
#include "panels/lesson_panel.h"
#include "panels/matrix_inspector.h"
#include "panels/solver_panel.h"
#include "plots/plot_panel.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_matrices.h"
#include "shipped_scenarios.h"

namespace redlab::gui {
namespace {

LessonStep step(const char* title, LessonState state) {
  LessonStep made;
  made.title.english = title;
  made.text.english = std::string("What ") + title + " shows, in a few sentences.";
  made.watch.english = "Watch the arm.";
  made.state = std::move(state);
  return made;
}

// Example 2.6 with three steps: the start, t = 2 s with damped least squares and the joint
// rates plotted, and the matrices with J_e in view.
Scenario lessonOnExample26() {
  Scenario scene = samples::shipped("example-2.6");
  LessonState start;
  start.mode = LessonMode::Trajectory;
  LessonState damped;
  damped.mode = LessonMode::Trajectory;
  damped.time = 2.0;
  ResolverSettings dls;
  dls.method = Method::DampedLeastSquares;
  dls.lambda = 0.2;
  damped.method = dls;
  damped.view = LessonView::JointRates;
  LessonState matrices;
  matrices.mode = LessonMode::Trajectory;
  matrices.time = 1.0;
  matrices.view = LessonView::Matrices;
  matrices.matrix = "J_e";
  Lesson lesson;
  lesson.steps = {step("The start", start), step("Damped", damped), step("The matrices", matrices)};
  lesson.steps[0].highlights = {LessonHighlight{LessonHighlight::Kind::Link, 1, {}},
                                LessonHighlight{LessonHighlight::Kind::Target, -1, {}}};
  scene.lesson = lesson;
  return scene;
}

// Example 2.4 (a) with one exercise step that asks for q-dot.
Scenario exerciseOnExample24a() {
  Scenario scene = samples::shipped("example-2.4a");
  LessonStep asked = step("Your turn", LessonState{});
  LessonExercise exercise;
  exercise.id = "test-rates";
  exercise.question.english = "Find the joint rates.";
  exercise.answer = AnswerKind::JointRates;
  asked.exercise = exercise;
  Lesson lesson;
  lesson.steps = {asked};
  scene.lesson = lesson;
  return scene;
}

class LessonPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->show();
    QApplication::setActiveWindow(window_.get());
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    document().setRunning(false);
  }
  void TearDown() override { window_.reset(); }

  SceneDocument& document() { return window_->document(); }
  LessonPanel& lesson() { return *window_->lessonPanel(); }
  QTabWidget& sideTabs() { return *window_->findChild<QTabWidget*>("sidePanel"); }
  MatrixInspector& inspector() { return *window_->findChild<MatrixInspector*>(); }
  void open(const Scenario& scene) {
    ASSERT_TRUE(document().loadScenario(scene).isEmpty())
        << document().statusMessage().toStdString();
    QCoreApplication::processEvents();  // the lesson opens on the next turn of the loop
    ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  }
  // The sample of the run on screen nearest `time`, within half a step.
  bool cursorNear(double time) {
    const auto& run = document().trajectory();
    if (!run)
      return false;
    const double dt = document().scenario().plan.period / document().scenario().plan.intervals;
    return std::abs(run->history.time(document().cursor()) - time) <= 0.5 * dt + 1e-12;
  }

  std::unique_ptr<MainWindow> window_;
};

TEST_F(LessonPanelTest, TheTabComesToTheFrontWithALessonAndHidesWithout) {
  const int tab = sideTabs().indexOf(&lesson());
  ASSERT_GE(tab, 0);
  EXPECT_FALSE(sideTabs().isTabVisible(tab));
  open(lessonOnExample26());
  EXPECT_TRUE(sideTabs().isTabVisible(tab));
  EXPECT_EQ(sideTabs().currentWidget(), &lesson());
  EXPECT_EQ(lesson().counterLabel()->text(), "Step 1 of 3");
  EXPECT_TRUE(lesson().titleLabel()->text().contains("The start"));
  EXPECT_TRUE(lesson().watchLabel()->text().contains("Watch the arm."));
  EXPECT_FALSE(lesson().backButton()->isEnabled());
  // The first step's highlights reach the canvas.
  EXPECT_EQ(window_->canvas()->overlays().highlights.size(), 2u);

  Scenario plain = samples::shipped("example-2.6");
  plain.lesson.reset();
  plain.name = "no-lesson";
  open(plain);
  EXPECT_FALSE(lesson().hasLesson());
  EXPECT_FALSE(sideTabs().isTabVisible(tab));
  EXPECT_TRUE(window_->canvas()->overlays().highlights.empty());
}

// A compare scene's first step leaves its compare list out; the scene remembered as opened
// (Reset to the example) keeps it, and so its later compare steps still show the ghosts.
TEST_F(LessonPanelTest, AFileOpenedWithALessonIsRememberedAsItWasLoaded) {
  ASSERT_TRUE(window_->openScenario(":/scenarios/compare-pinv-dls.json").isEmpty());
  QCoreApplication::processEvents();
  ASSERT_TRUE(lesson().hasLesson());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_TRUE(document().ghosts().empty());
  ASSERT_TRUE(window_->resetToLoadedScene().isEmpty());
  QCoreApplication::processEvents();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_EQ(lesson().currentStep(), 0);
  EXPECT_FALSE(lesson().lessonScene().variants.empty());
  lesson().next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_FALSE(document().ghosts().empty());
}

TEST_F(LessonPanelTest, NextAndBackWalkTheSteps) {
  open(lessonOnExample26());
  QTest::mouseClick(lesson().nextButton(), Qt::LeftButton);
  EXPECT_EQ(lesson().currentStep(), 1);
  EXPECT_EQ(lesson().counterLabel()->text(), "Step 2 of 3");
  QTest::mouseClick(lesson().nextButton(), Qt::LeftButton);
  EXPECT_EQ(lesson().currentStep(), 2);
  EXPECT_FALSE(lesson().nextButton()->isEnabled());
  QTest::mouseClick(lesson().backButton(), Qt::LeftButton);
  EXPECT_EQ(lesson().currentStep(), 1);
}

TEST_F(LessonPanelTest, PageDownAndPageUpWalkTheStepsAlsoFromANumberField) {
  open(lessonOnExample26());
  NumberField* field = window_->solverPanel()->findChild<NumberField*>();
  ASSERT_NE(field, nullptr);
  for (int tab = 0; tab < sideTabs().count(); ++tab)
    if (sideTabs().tabText(tab) == "Solver")
      sideTabs().setCurrentIndex(tab);  // where the field is
  field->setFocus(Qt::OtherFocusReason);
  ASSERT_EQ(QApplication::focusWidget(), field);
  QTest::keyClick(field, Qt::Key_PageDown);
  EXPECT_EQ(lesson().currentStep(), 1);
  ASSERT_EQ(QApplication::focusWidget(), field);
  QTest::keyClick(field, Qt::Key_PageDown);
  EXPECT_EQ(lesson().currentStep(), 2);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_PageUp);
  EXPECT_EQ(lesson().currentStep(), 1);
}

TEST_F(LessonPanelTest, PageDownLeavesTheMatrixAnswerFieldForTheNextStep) {
  Scenario scene = exerciseOnExample24a();
  scene.lesson->steps[0].exercise->answer = AnswerKind::Jacobian;
  scene.lesson->steps.push_back(step("After", LessonState{}));
  open(scene);
  QWidget* field = lesson().exerciseBox()->answerField();
  ASSERT_TRUE(field->isVisible());
  field->setFocus(Qt::OtherFocusReason);
  ASSERT_EQ(QApplication::focusWidget(), field);
  QTest::keyClicks(field, "1, 0; 0, 1");
  QTest::keyClick(field, Qt::Key_PageDown);
  EXPECT_EQ(lesson().currentStep(), 1);
}

TEST_F(LessonPanelTest, AStepShowsItsModeTimeMethodAndView) {
  open(lessonOnExample26());
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_EQ(document().cursor(), 0);
  lesson().next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_TRUE(cursorNear(2.0));
  EXPECT_EQ(document().settings().method, Method::DampedLeastSquares);
  EXPECT_DOUBLE_EQ(document().settings().lambda, 0.2);
  EXPECT_EQ(window_->plotPanel()->shownPlot(), PlotKind::JointRates);

  lesson().next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_TRUE(cursorNear(1.0));
  EXPECT_EQ(document().settings().method, samples::shipped("example-2.6").problem.settings.method);
  EXPECT_EQ(sideTabs().currentWidget(), &inspector());
  EXPECT_EQ(inspector().highlightedMatrix(), "J_e");
  QLabel* title = inspector().matrixTitle("J_e");
  ASSERT_NE(title, nullptr);
  EXPECT_FALSE(title->styleSheet().isEmpty());
  EXPECT_TRUE(inspector().matrixTitle("q")->styleSheet().isEmpty());
}

// A step whose view is a side tab brings it to the front; the step after it, with a plot view,
// brings the lesson's text back rather than leaving the class on the side tab.
TEST_F(LessonPanelTest, AStepAfterASideViewBringsTheTextBack) {
  Scenario scene = lessonOnExample26();
  std::swap(scene.lesson->steps[1], scene.lesson->steps[2]);  // matrices, then a plot view
  open(scene);
  lesson().next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_EQ(sideTabs().currentWidget(), &inspector());
  lesson().next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_EQ(window_->plotPanel()->shownPlot(), PlotKind::JointRates);
  EXPECT_EQ(sideTabs().currentWidget(), &lesson());
}

TEST_F(LessonPanelTest, BackToThisStepRestoresTheStepAfterTheUserLeftIt) {
  open(lessonOnExample26());
  lesson().next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !lesson().restoreButton()->isEnabled(); }, 2000));
  Eigen::VectorXd moved = document().session().livePosture();
  moved[1] += 0.3;
  ASSERT_TRUE(document().setPosture(moved).isEmpty());
  ASSERT_TRUE(document().setMethod(Method::PseudoInverse).isEmpty());
  ASSERT_TRUE(QTest::qWaitFor([&] { return lesson().restoreButton()->isEnabled(); }, 2000));

  QTest::mouseClick(lesson().restoreButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 10000));
  EXPECT_EQ(lesson().currentStep(), 1);
  EXPECT_EQ(document().settings().method, Method::DampedLeastSquares);
  EXPECT_TRUE(
      document().session().livePosture().isApprox(document().scenario().plan.initialPosture));
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_TRUE(cursorNear(2.0));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !lesson().restoreButton()->isEnabled(); }, 2000));
}

TEST_F(LessonPanelTest, WalkingTheLessonAddsNoUndoStep) {
  open(lessonOnExample26());
  const QUndoStack& stack = window_->undo().stack();
  const int opened = stack.count();
  lesson().next();
  lesson().next();
  lesson().back();
  lesson().backToStep();
  EXPECT_EQ(stack.count(), opened);
  // An edit after it is one step, and its undo brings back the step's scene.
  ASSERT_TRUE(document().setMethod(Method::PseudoInverse).isEmpty());
  EXPECT_EQ(stack.count(), opened + 1);
  window_->undo().stack().undo();
  EXPECT_EQ(document().settings().method, Method::DampedLeastSquares);
}

// The steps that lead up to a joint-rates exercise hide q-dot as well; the step after it shows
// it again (Problem 2.2's lesson opens on the problem's text, not on its answer).
TEST_F(LessonPanelTest, TheStepsBeforeAJointRatesExerciseHideTheRatesToo) {
  Scenario scene = exerciseOnExample24a();
  LessonStep before = step("The problem", LessonState{});
  LessonStep after = step("The answer", LessonState{});
  scene.lesson->steps.insert(scene.lesson->steps.begin(), before);
  scene.lesson->steps.push_back(after);
  open(scene);
  ASSERT_EQ(lesson().currentStep(), 0);
  EXPECT_TRUE(window_->canvas()->overlays().ratesHidden);
  lesson().next();
  EXPECT_TRUE(window_->canvas()->overlays().ratesHidden);
  lesson().next();
  EXPECT_FALSE(window_->canvas()->overlays().ratesHidden);
}

TEST_F(LessonPanelTest, AnExerciseHidesTheJointRatesUntilTheStudentTries) {
  open(exerciseOnExample24a());
  ASSERT_EQ(document().mode(), RunMode::Rates);
  ExerciseBox* box = lesson().exerciseBox();
  ASSERT_TRUE(box->isVisible());
  EXPECT_TRUE(window_->canvas()->overlays().ratesHidden);
  EXPECT_TRUE(window_->canvas()->overlays().armLabels);
  inspector().refreshNow();
  for (const LabelledMatrix& matrix : inspector().matrices())
    EXPECT_NE(matrix.role, MatrixRole::Rate) << matrix.key;
  EXPECT_TRUE(box->dataText().contains("x-dot"));

  // Input that cannot be read is said inline, stays in the field and is no try.
  box->setAnswerText("0.1, zero");
  QTest::mouseClick(box->checkButton(), Qt::LeftButton);
  EXPECT_TRUE(box->feedbackText().contains("could not be read"));
  EXPECT_EQ(box->answerText(), "0.1, zero");
  EXPECT_TRUE(window_->canvas()->overlays().ratesHidden);

  // Asking for the worked steps counts as a try: q-dot comes back.
  QTest::mouseClick(box->workedStepsButton(), Qt::LeftButton);
  EXPECT_TRUE(box->workedStepsShown());
  EXPECT_FALSE(window_->canvas()->overlays().ratesHidden);
  inspector().refreshNow();
  EXPECT_NE(matrixByKey(inspector().matrices(), "qdot"), nullptr);
}

// Example 2.4 (b)'s exercise: q-dot of damped least squares at the singular posture, worked out
// here from J_e (Eq. 2.47), typed, and checked component by component.
TEST_F(LessonPanelTest, AnExerciseAnswerIsCheckedComponentByComponent) {
  const Scenario scene = samples::shipped("example-2.4b");
  open(scene);
  int exerciseStep = -1;
  for (int k = 0; k < lesson().stepCount() && exerciseStep < 0; ++k)
    if (scene.lesson->steps[k].exercise)
      exerciseStep = k;
  ASSERT_GE(exerciseStep, 0);
  lesson().showStep(exerciseStep);
  ExerciseBox* box = lesson().exerciseBox();
  ASSERT_TRUE(box->isVisible()) << "an exercise keeps the Lesson tab in front";
  EXPECT_EQ(sideTabs().currentWidget(), &lesson());

  const Eigen::MatrixXd J =
      endEffectorJacobian(scene.problem.model, scene.plan.initialPosture, scene.problem.space);
  const double lambda = scene.problem.settings.lambda;
  const Eigen::MatrixXd damped =
      J.transpose() *
      (J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows()))
          .inverse();
  const Eigen::VectorXd rates = damped * scene.velocity->taskRate;
  const auto typed = [](const Eigen::VectorXd& values) {
    QStringList parts;
    for (double value : values)
      parts << QString::number(value, 'g', 12);
    return parts.join(", ");
  };
  box->setAnswerText(typed(rates));
  QTest::mouseClick(box->checkButton(), Qt::LeftButton);
  EXPECT_TRUE(box->answerRight()) << box->feedbackText().toStdString();
  EXPECT_EQ(box->feedbackText().count("✓"), rates.size());
  EXPECT_FALSE(window_->canvas()->overlays().ratesHidden);

  Eigen::VectorXd off = rates;
  off[1] += 0.05;
  box->setAnswerText(typed(off));
  QTest::mouseClick(box->checkButton(), Qt::LeftButton);
  EXPECT_FALSE(box->answerRight());
  EXPECT_EQ(box->feedbackText().count("✗"), 1) << box->feedbackText().toStdString();
  EXPECT_EQ(box->feedbackText().count("✓"), rates.size() - 1);
  EXPECT_EQ(box->answerText(), typed(off));
}

}  // namespace
}  // namespace redlab::gui
