// The app's number fields read what the command line reads (redlab/text/number_parsing.h):
// pi/2, 2*pi/3 and 1e-3 typed into a real field, and lists "a, b, c"; a bad entry is refused
// with the core's message, which the panel shows inline beside the red frame.

#include <gtest/gtest.h>

#include <QApplication>
#include <QKeyEvent>
#include <QSignalSpy>
#include <QTest>

#include <utility>

#include "controls/number_field.h"
#include "controls/number_list.h"
#include "panels/solver_panel.h"
#include "redlab/math_constants.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

// Types `text` into `field` and presses Enter, as a user would.
void typeInto(NumberField& field, const QString& text) {
  field.setFocus();
  field.selectAll();
  QTest::keyClicks(&field, text);
  QTest::keyClick(&field, Qt::Key_Return);
}

class NumberFieldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    field_.show();
    field_.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&field_));
  }

  NumberField field_{"q2", between(-4.0, 4.0), "rad"};
};

TEST_F(NumberFieldTest, TakesPiOverTwoAsTheCommandLineDoes) {
  QSignalSpy edits(&field_, &NumberField::valueEdited);
  typeInto(field_, "pi/2");
  ASSERT_EQ(edits.count(), 1);
  EXPECT_DOUBLE_EQ(edits.at(0).at(0).toDouble(), kPi / 2);
  EXPECT_NEAR(field_.value(), 1.5708, 5e-5);
  EXPECT_FALSE(field_.showsRefusedEntry());
  EXPECT_EQ(field_.text(), "1.57079632679 rad");

  typeInto(field_, "2*pi/3 rad");
  EXPECT_DOUBLE_EQ(field_.value(), 2 * kPi / 3);
  typeInto(field_, "-1e-3");
  EXPECT_DOUBLE_EQ(field_.value(), -1e-3);
  EXPECT_EQ(edits.count(), 3);
}

TEST_F(NumberFieldTest, RefusesAWordWithTheCoresMessage) {
  typeInto(field_, "0.5");
  QSignalSpy refusals(&field_, &NumberField::entryRejected);
  typeInto(field_, "abc");
  ASSERT_EQ(refusals.count(), 1);
  EXPECT_EQ(refusals.at(0).at(0).toString(),
            "q2: 'abc' is not a number (write e.g. 0.25, -1e-3, pi/12 or 2*pi/3); "
            "q2 must be a number from -4 to 4 rad");
  EXPECT_TRUE(field_.showsRefusedEntry());
  EXPECT_EQ(field_.text(), "abc") << "the entry stays where it was typed";
  EXPECT_EQ(field_.value(), 0.5);
  // Inside the grammar but outside the range: the range's message, as before.
  typeInto(field_, "2*pi");
  ASSERT_EQ(refusals.count(), 2);
  EXPECT_TRUE(refusals.at(1).at(0).toString().startsWith("q2 = 2*pi refused: q2 must be"))
      << refusals.at(1).at(0).toString().toStdString();
}

TEST_F(NumberFieldTest, UpAndDownStepButThePageKeysAndEscAreLeftToTheWindow) {
  field_.setValue(1.0);
  field_.setSingleStep(0.5);
  field_.setFocus();
  QSignalSpy edits(&field_, &NumberField::valueEdited);
  // A window shortcut sees Page Up and Down (a lesson's presenter keys) and Esc (the window's
  // one Esc, which drops the entry and gives the keys back); Up and Down it does not.
  for (const auto& [key, claimed] :
       {std::pair{Qt::Key_PageUp, false}, std::pair{Qt::Key_PageDown, false},
        std::pair{Qt::Key_Escape, false}, std::pair{Qt::Key_Up, true},
        std::pair{Qt::Key_Down, true}}) {
    QKeyEvent probe(QEvent::ShortcutOverride, key, Qt::NoModifier);
    probe.ignore();
    QApplication::sendEvent(&field_, &probe);
    EXPECT_EQ(probe.isAccepted(), claimed) << QKeySequence(key).toString().toStdString();
  }
  QTest::keyClick(&field_, Qt::Key_PageUp);
  QTest::keyClick(&field_, Qt::Key_PageDown);
  EXPECT_EQ(edits.count(), 0);
  QTest::keyClick(&field_, Qt::Key_Up);
  ASSERT_EQ(edits.count(), 1);
  EXPECT_DOUBLE_EQ(edits.front().front().toDouble(), 1.5);
}

TEST_F(NumberFieldTest, EscWithNoWindowActionStillDropsTheEntry) {
  // A field outside the main window (no Esc action there): its own Esc brings back the value.
  field_.setValue(0.5);
  field_.setFocus();
  field_.selectAll();
  QSignalSpy edits(&field_, &NumberField::valueEdited);
  QTest::keyClicks(&field_, "3");
  ASSERT_EQ(field_.text(), "3");
  QTest::keyClick(&field_, Qt::Key_Escape);
  EXPECT_EQ(field_.text(), "0.5 rad");
  EXPECT_EQ(field_.value(), 0.5);
  EXPECT_EQ(edits.count(), 0);
}

TEST(NumberListText, ReadsTheCommandLinesListsAndNamesTheBadItem) {
  const NumberListParse list = parseNumberList("1, pi/2, 1e-3", 3, /*strictlyPositive=*/true);
  ASSERT_TRUE(list.problem.isEmpty()) << list.problem.toStdString();
  EXPECT_DOUBLE_EQ(list.values[0], 1.0);
  EXPECT_DOUBLE_EQ(list.values[1], kPi / 2);
  EXPECT_DOUBLE_EQ(list.values[2], 1e-3);
  // The item is quoted as typed, its space included, as the command line quotes it.
  EXPECT_EQ(parseNumberList("1, abc, 1", 3, true).problem,
            "item 2 ' abc' is not a number (write e.g. 0.25, -1e-3, pi/12 or 2*pi/3)");
  EXPECT_EQ(parseNumberList("1, 1", 3, true).problem,
            "needs 3 numbers > 0 separated by commas, got 2");
  EXPECT_EQ(parseNumberList("1, -pi", 2, false).problem, "item 2 is -3.14159, it must be >= 0");
  EXPECT_TRUE(parseNumberList("-0.5, pi", 2, false, /*anySign=*/true).problem.isEmpty());
  // What a list field shows reads back as the same list.
  const Eigen::Vector3d shown(1.0, 0.1, 1e-5);
  EXPECT_EQ(formatNumberList(shown), "1, 0.1, 1e-05");
  EXPECT_EQ(parseNumberList(formatNumberList(shown), 3, true).values, Eigen::VectorXd(shown));
}

class NumberFieldInWindowTest : public test::WindowTest {};

// In the window: the solver panel's line under the fields shows the core's message.
TEST_F(NumberFieldInWindowTest, SolverPanelShowsTheCoresMessageInline) {
  SolverPanel& panel = *window_.solverPanel();
  ASSERT_TRUE(document().setMethod(Method::DampedLeastSquares).isEmpty());
  NumberField& lambda = *panel.lambdaField();
  typeInto(lambda, "pi/10");
  EXPECT_DOUBLE_EQ(document().settings().lambda, kPi / 10);
  EXPECT_TRUE(panel.message().isEmpty()) << panel.message().toStdString();
  typeInto(lambda, "abc");
  EXPECT_TRUE(lambda.showsRefusedEntry());
  EXPECT_TRUE(panel.message().contains("'abc' is not a number (write e.g. 0.25"))
      << panel.message().toStdString();
  EXPECT_DOUBLE_EQ(document().settings().lambda, kPi / 10);
}

}  // namespace
}  // namespace redlab::gui
