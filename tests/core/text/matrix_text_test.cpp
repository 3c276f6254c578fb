// Matrix text in both layouts (matrix_text.h): the book's, which the matrix inspector shows and
// copies as text or LaTeX, and the terminal's, which `redundancy-cli rates --verbose` prints.

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>

#include "redlab/text/matrix_text.h"

namespace redlab {
namespace {

TEST(MatrixText, PrintsBracketedColumnsAndBmatrix) {
  EXPECT_EQ(formatEntry(-0.00001), "0.0000");
  EXPECT_EQ(formatEntry(-0.15114), "-0.1511");
  EXPECT_EQ(formatEntry(std::numeric_limits<double>::infinity()), "undefined");

  Eigen::MatrixXd a(3, 2);
  a << 1.0, -0.96593, 0.0, 12.5, 2.0, 0.25;
  const LabelledMatrix matrix{"A", "A", "2.14", "", a};
  const std::string text = formatMatrixText(matrix);
  EXPECT_EQ(text,
            "    ⎡  1.0000  -0.9659  ⎤\n"
            "A = ⎢  0.0000  12.5000  ⎥   (Eq. 2.14)\n"
            "    ⎣  2.0000   0.2500  ⎦");
  EXPECT_EQ(formatMatrixLatex(matrix),
            "% A\n\\[\nA = \\begin{bmatrix}\n"
            " 1.0000 & -0.9659 \\\\\n 0.0000 & 12.5000 \\\\\n 2.0000 & 0.2500\n"
            "\\end{bmatrix} \\tag{2.14}\n\\]");
  const LabelledMatrix row{"w", "w", "", "", Eigen::RowVector2d(1.0, 2.0)};
  EXPECT_EQ(formatMatrixText(row), "w = [  1.0000  2.0000  ]");
  EXPECT_EQ(formatMatrixText({"E", "E", "", "", Eigen::MatrixXd()}), "E = (empty)");
}

// The methods beyond chapter 2 cite their paper where the book's matrices cite an equation:
// "(Eq. Flacco 2015)" was shown before.
TEST(MatrixText, CitesAPaperWithoutCallingItAnEquation) {
  EXPECT_EQ(equationReference("2.14"), "Eq. 2.14");
  EXPECT_EQ(equationReference("Flacco 2015"), "Flacco 2015");
  EXPECT_EQ(equationReference(""), "");
  const LabelledMatrix scale{"s", "s", "Flacco 2015", "", Eigen::MatrixXd::Constant(1, 1, 0.95)};
  const std::string text = formatMatrixText(scale);
  EXPECT_NE(text.find("(Flacco 2015)"), std::string::npos) << text;
  EXPECT_EQ(text.find("Eq."), std::string::npos) << text;
}

TEST(MatrixText, TerminalLayoutPadsEveryEntryToTheWidest) {
  Eigen::MatrixXd a(2, 3);
  a << 1.0, -0.61237, -0.48296, 0.0, 0.61237, 12.5;
  std::ostringstream out;
  writeMatrix(out, "J_e", a);
  EXPECT_EQ(out.str(),
            "J_e =\n"
            "  [  1.0000  -0.6124  -0.4830 ]\n"
            "  [  0.0000   0.6124  12.5000 ]\n");
  std::ostringstream empty;
  writeMatrix(empty, "E", Eigen::MatrixXd());
  EXPECT_EQ(empty.str(), "E =\n");
}

TEST(MatrixText, TerminalVectorsAndListsUseTheBooksDecimals) {
  std::ostringstream out;
  writeNumberedVector(out, "q", "-dot", Eigen::Vector2d(0.44656, -12.0), {"m/s", "rad/s"});
  EXPECT_EQ(out.str(),
            "  q1-dot =   0.4466 m/s\n"
            "  q2-dot = -12.0000 rad/s\n");
  std::ostringstream unitless;
  writeNumberedVector(unitless, "e", "", Eigen::Vector2d(-0.00001, 1.0), {});
  EXPECT_EQ(unitless.str(), "  e1 = 0.0000\n  e2 = 1.0000\n");
  EXPECT_EQ(formatList(Eigen::Vector3d(0.5, -0.00001, std::numeric_limits<double>::infinity())),
            "0.5000, 0.0000, undefined");
  EXPECT_EQ(formatList(Eigen::VectorXd()), "");
}

}  // namespace
}  // namespace redlab
