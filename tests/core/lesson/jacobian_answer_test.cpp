// Problem 2.1 (b): a Jacobian typed as expressions in q1..q3 and l1..l3 is compared with the
// core's endEffectorJacobian() at random postures and link lengths, so any equal form is right.

#include <gtest/gtest.h>

#include <string>

#include "lesson_scenes.h"
#include "redlab/lesson/exercise_check.h"

namespace redlab {
namespace {

using lesson_test::exerciseOf;
using lesson_test::kProblem22aPosture;
using lesson_test::rrpVelocityScene;

// The RRP Jacobian derived by hand from tip = l1 u(q1) + (l2 + l3 + q3) u(q1 + q2)
// (docs/methods.md, "RRP"), written out in full in both rows.
const std::string kRow1 =
    "-l1*sin(q1) - (l2 + l3 + q3)*sin(q1 + q2), -(l2 + l3 + q3)*sin(q1 + q2), cos(q1 + q2)";
const std::string kRow2 =
    "l1*cos(q1) + (l2 + l3 + q3)*cos(q1 + q2), (l2 + l3 + q3)*cos(q1 + q2), sin(q1 + q2)";

AnswerCheck checkJacobian(const std::string& typed) {
  const Scenario scene = rrpVelocityScene(kProblem22aPosture);
  return checkAnswer(scene, exerciseOf(AnswerKind::Jacobian), typed);
}

TEST(JacobianAnswer, TheHandDerivedFormIsRight) {
  const AnswerCheck check = checkJacobian(kRow1 + "; " + kRow2);
  EXPECT_TRUE(check.inputProblem.empty()) << check.inputProblem;
  EXPECT_TRUE(check.right) << check.message;
  ASSERT_EQ(check.components.size(), 6u);
  EXPECT_EQ(check.message, "right");
}

TEST(JacobianAnswer, TheFormWithTheSumAngleExpandedIsRightToo) {
  // sin(q1 + q2) = sin q1 cos q2 + cos q1 sin q2 and cos(q1 + q2) = cos q1 cos q2 - sin q1 sin
  // q2, in every entry of the first row; and L written as q3 + l3 + l2.
  const std::string s = "(sin(q1)*cos(q2) + cos(q1)*sin(q2))";
  const std::string c = "(cos(q1)*cos(q2) - sin(q1)*sin(q2))";
  const std::string row1 =
      "-l1*sin(q1) - (q3 + l3 + l2)*" + s + ", -(q3 + l3 + l2)*" + s + ", " + c;
  const AnswerCheck check = checkJacobian(row1 + ";" + kRow2);
  EXPECT_TRUE(check.right) << check.message;
}

TEST(JacobianAnswer, OneFlippedSignIsWrongAndTheEntryIsNamed) {
  const std::string row2 =
      "l1*cos(q1) + (l2 + l3 + q3)*cos(q1 + q2), (l2 + l3 + q3)*cos(q1 + q2), -sin(q1 + q2)";
  const AnswerCheck check = checkJacobian(kRow1 + "; " + row2);
  EXPECT_TRUE(check.inputProblem.empty()) << check.inputProblem;
  EXPECT_FALSE(check.right);
  ASSERT_EQ(check.components.size(), 6u);
  for (const ComponentCheck& component : check.components) {
    SCOPED_TRACE(component.label);
    EXPECT_EQ(component.right, component.label != "J[2,3]");
  }
  // Component 5 in column-major order is row 2, column 3.
  EXPECT_EQ(check.components[5].label, "J[2,3]");
  EXPECT_NE(check.components[5].remark.find("J[2,3] at q = ("), std::string::npos)
      << check.components[5].remark;
  EXPECT_NE(check.components[5].remark.find("yours gives"), std::string::npos);
  EXPECT_NE(check.message.find("J[2,3]"), std::string::npos) << check.message;
}

TEST(JacobianAnswer, AnUnknownVariableIsNamed) {
  const AnswerCheck check = checkJacobian(kRow1 + "; " + kRow2 + " + q4");
  EXPECT_FALSE(check.right);
  EXPECT_TRUE(check.components.empty());
  EXPECT_NE(check.inputProblem.find("unknown variable q4"), std::string::npos)
      << check.inputProblem;
  // muparser's own constants are not the answer's names.
  const AnswerCheck builtIn = checkJacobian(kRow1 + "; " + kRow2 + " + 0*_pi");
  EXPECT_NE(builtIn.inputProblem.find("unknown variable _pi"), std::string::npos)
      << builtIn.inputProblem;
}

TEST(JacobianAnswer, ASyntaxErrorNamesTheRowAndColumn) {
  const std::string row2 =
      "l1*cos(q1) + (l2 + l3 + q3)*cos(q1 + q2), (l2 + l3 + q3)*cos(q1 + q2)),"
      " sin(q1 + q2)";
  const AnswerCheck check = checkJacobian(kRow1 + "; " + row2);
  EXPECT_FALSE(check.right);
  EXPECT_NE(check.inputProblem.find("row 2, column 2"), std::string::npos) << check.inputProblem;
}

TEST(JacobianAnswer, WrongShapesAndEmptyAnswersAreInputProblems) {
  EXPECT_EQ(checkJacobian(kRow1).inputProblem, "2 rows expected (separated by ';'), got 1");
  EXPECT_EQ(checkJacobian(kRow1 + "; cos(q1), 1").inputProblem, "row 2: 3 entries expected, got 2");
  EXPECT_NE(checkJacobian(kRow1 + "; cos(q1), , 1").inputProblem.find("row 2, column 2 is empty"),
            std::string::npos);
  EXPECT_NE(checkJacobian("  ").inputProblem.find("the answer is empty"), std::string::npos);
}

TEST(JacobianAnswer, PiIsTheOnlyConstant) {
  // cos(q1 + q2) written as sin(q1 + q2 + pi/2).
  const std::string row1 =
      "-l1*sin(q1) - (l2 + l3 + q3)*sin(q1 + q2), -(l2 + l3 + q3)*sin(q1 + "
      "q2), sin(q1 + q2 + pi/2)";
  EXPECT_TRUE(checkJacobian(row1 + "; " + kRow2).right);
}

}  // namespace
}  // namespace redlab
