// Examples 2.2-2.5 of the chapter through the command line, read back from --json.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace redlab::cli::testing {
namespace {

// The book prints 4 decimals.
constexpr double kBookTolerance = 1e-4;
const std::string kRegular = "--arm PRR --q 0.25,pi/12,pi/3 --xdot 0.5,0";
const std::string kSingular = "--arm PRR --q 0.25,pi/2,0 --xdot 0.5,0";
const std::string kOrientationTask = " --extra orientation --zdot pi/12";
const std::string kExample2_5Weights = " --we 3,3 --wc 1 --wv 0.1,0.1,0.1";

nlohmann::json runJson(const std::string& line, int expectedExit = 0) {
  const CliRun run = runCliLine(line + " --json");
  EXPECT_EQ(run.exitCode, expectedExit) << line << "\n" << run.err;
  EXPECT_FALSE(mentionsNan(run.out + run.err)) << run.out;
  try {
    return nlohmann::json::parse(run.out);
  } catch (const nlohmann::json::exception& error) {
    ADD_FAILURE() << "not one JSON object: " << error.what() << "\n" << run.out;
    return nlohmann::json::object();
  }
}

void expectBookValues(const nlohmann::json& values, const std::vector<double>& book) {
  ASSERT_TRUE(values.is_array()) << values;
  ASSERT_EQ(values.size(), book.size());
  for (std::size_t i = 0; i < book.size(); ++i)
    EXPECT_NEAR(values[i].get<double>(), book[i], kBookTolerance) << "entry " << i + 1;
}

TEST(BookExamples, Example2_2aPseudoInverseAtTheRegularPosture) {
  // The decimal form of the brief and the pi form give the same answer.
  for (const std::string& posture :
       {kRegular, std::string("--q 0.25,0.2618,1.0472 --xdot 0.5,0")}) {
    const nlohmann::json report = runJson("rates " + posture + " --method pinv");
    EXPECT_EQ(report["method"], "pinv");
    EXPECT_EQ(report["status"], "ok");
    expectBookValues(report["qdot"], {0.4466, 0.0319, -0.1511});
    expectBookValues(report["task_error"], {0.0, 0.0});
    EXPECT_EQ(report["rank"], 2);
    EXPECT_EQ(report["singular_values"].size(), 2u);
  }
}

TEST(BookExamples, Example2_2bRowRankFailsAtTheSingularPosture) {
  const CliRun text = runCliLine("rates " + kSingular + " --method rowrank");
  EXPECT_EQ(text.exitCode, 3);
  EXPECT_NE(text.err.find("rowrank failed at this posture"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("singular"), std::string::npos) << text.err;
  EXPECT_EQ(lineCount(text.err), 1);
  EXPECT_EQ(text.out.find("q-dot"), std::string::npos) << "no rates without an answer";

  const nlohmann::json report = runJson("rates " + kSingular + " --method rowrank", 3);
  EXPECT_EQ(report["status"], "singular matrix");
  EXPECT_FALSE(report["message"].get<std::string>().empty());
  EXPECT_TRUE(report["qdot"].is_null());
  EXPECT_EQ(report["rank"], 1);
  EXPECT_TRUE(report["condition_number"].is_null()) << "infinity has no JSON form";
}

TEST(BookExamples, Example2_2bPseudoInverseWorksAtTheSingularPosture) {
  const nlohmann::json report = runJson("rates " + kSingular + " --method pinv");
  expectBookValues(report["qdot"], {0.2222, -0.2222, -0.1111});
  expectBookValues(report["singular_values"], {1.5, 0.0});
  EXPECT_EQ(report["rank"], 1);
}

TEST(BookExamples, Example2_3AugmentedJacobianWithTheOrientationTask) {
  const nlohmann::json report =
      runJson("rates " + kRegular + " --method augmented" + kOrientationTask);
  // Erratum E4: the book prints -0.7010 for q2-dot; its own J_a^-1 gives -0.0701.
  expectBookValues(report["qdot"], {0.6174, -0.0701, 0.3319});
  expectBookValues(report["extra_error"], {0.0});
  ASSERT_TRUE(report["determinant"].is_number());
  EXPECT_NEAR(report["determinant"].get<double>(), 0.5 * std::cos(3.14159265358979 / 12), 1e-9);
}

TEST(BookExamples, AugmentedJacobianFailsAtAnAlgorithmicSingularity) {
  // q2 = pi/2, q3 = -pi/2: J_e has full rank but det(J_a) = l2 cos q2 = 0 (Sec. 2.2.1.2).
  const std::string line =
      "rates --q 0.25,pi/2,-pi/2 --xdot 0.5,0 --method augmented" + kOrientationTask;
  const CliRun text = runCliLine(line);
  EXPECT_EQ(text.exitCode, 3);
  EXPECT_NE(text.err.find("algorithmic"), std::string::npos) << text.err;
  const nlohmann::json report = runJson(line, 3);
  EXPECT_EQ(report["status"], "algorithmic singularity");
  EXPECT_TRUE(report["qdot"].is_null());
  EXPECT_TRUE(report.contains("determinant"));
}

TEST(BookExamples, Example2_4DampedLeastSquares) {
  const nlohmann::json regular = runJson("rates " + kRegular + " --method dls --lambda 0.1");
  expectBookValues(regular["qdot"], {0.4379, 0.0239, -0.1498});
  expectBookValues(regular["task_error"], {-0.0044, -0.0048});
  const nlohmann::json singular = runJson("rates " + kSingular + " --method dls --lambda 0.1");
  expectBookValues(singular["qdot"], {0.2212, -0.2212, -0.1106});
  expectBookValues(singular["task_error"], {-0.0022, 0.0});
  // dls with lambda 0.1 is the default.
  const nlohmann::json byDefault = runJson("rates " + kRegular);
  EXPECT_EQ(byDefault["method"], "dls");
  expectBookValues(byDefault["qdot"], {0.4379, 0.0239, -0.1498});
}

// The book labels both parts "(b)" (erratum T7); the first is part (a).
TEST(BookExamples, Example2_5ConfigurationControl) {
  const std::string flags = " --method config" + kOrientationTask + kExample2_5Weights;
  const nlohmann::json regular = runJson("rates " + kRegular + flags);
  expectBookValues(regular["qdot"], {0.5764, -0.0283, 0.2338});
  expectBookValues(regular["task_error"], {-0.0192, 0.0129});
  expectBookValues(regular["extra_error"], {-0.0562});
  const nlohmann::json singular = runJson("rates " + kSingular + flags);
  expectBookValues(singular["qdot"], {0.5669, -0.0373, 0.2461});
  expectBookValues(singular["extra_error"], {-0.0530});
}

TEST(BookExamples, NullSpaceReportsBothParts) {
  const nlohmann::json report = runJson("rates " + kRegular + " --method nullspace --v 1,0,0");
  expectBookValues(report["particular_rate"], {0.4466, 0.0319, -0.1511});
  ASSERT_EQ(report["homogeneous_rate"].size(), 3u);
  ASSERT_EQ(report["qdot"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(
        report["qdot"][i].get<double>(),
        report["particular_rate"][i].get<double>() + report["homogeneous_rate"][i].get<double>(),
        1e-12);
  // The homogeneous part does not disturb the end-effector.
  expectBookValues(report["task_error"], {0.0, 0.0});
}

TEST(BookExamples, TextReportShowsRatesWithUnits) {
  const CliRun run = runCliLine("rates " + kRegular + " --method pinv");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.err.empty());
  EXPECT_NE(run.out.find("q1-dot =  0.4466 m/s"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("q2-dot =  0.0319 rad/s"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("q3-dot = -0.1511 rad/s"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("J_e q-dot - x-dot"), std::string::npos) << run.out;
}

TEST(BookExamples, VerboseShowsTheMatricesInTheBookLayout) {
  const CliRun pinv = runCliLine("rates " + kRegular + " --method pinv --verbose");
  EXPECT_EQ(pinv.exitCode, 0) << pinv.err;
  // Eq. 2.22 and Eq. 2.24.
  EXPECT_NE(pinv.out.find("1.0000  -0.6124  -0.4830"), std::string::npos) << pinv.out;
  EXPECT_NE(pinv.out.find("0.0000   0.6124   0.1294"), std::string::npos) << pinv.out;
  EXPECT_NE(pinv.out.find("0.8931   0.9974"), std::string::npos) << pinv.out;
  EXPECT_NE(pinv.out.find("sigma ="), std::string::npos) << pinv.out;

  const CliRun augmented =
      runCliLine("rates " + kRegular + " --method augmented --verbose" + kOrientationTask);
  EXPECT_NE(augmented.out.find("J_a^-1 ="), std::string::npos) << augmented.out;
  EXPECT_NE(augmented.out.find("0.0000   2.0706  -0.2679"), std::string::npos) << augmented.out;

  const CliRun config = runCliLine("rates " + kRegular + " --method config --verbose" +
                                   kOrientationTask + kExample2_5Weights);
  for (const char* title : {"W_e =", "W_c =", "W_v =", "J_e^T W_e J_e + J_c^T W_c J_c + W_v ="})
    EXPECT_NE(config.out.find(title), std::string::npos) << title << "\n" << config.out;
  EXPECT_NE(config.out.find("3.0000  0.0000"), std::string::npos) << config.out;

  const CliRun nullSpace = runCliLine("rates " + kRegular + " --method nullspace --verbose");
  EXPECT_NE(nullSpace.out.find("I - J_e^+ J_e ="), std::string::npos) << nullSpace.out;
  const CliRun dls = runCliLine("rates " + kRegular + " --verbose");
  EXPECT_NE(dls.out.find("(J_e^T J_e + lambda^2 I)^-1 J_e^T ="), std::string::npos) << dls.out;
}

TEST(BookExamples, VerboseJsonCarriesTheMatrices) {
  const nlohmann::json report = runJson("rates " + kRegular + " --method pinv --verbose");
  ASSERT_TRUE(report.contains("matrices"));
  const nlohmann::json& jacobian = report["matrices"]["J_e"];
  ASSERT_EQ(jacobian.size(), 2u);
  expectBookValues(jacobian[0], {1.0, -0.6124, -0.4830});
  // Erratum E2: the book prints 0.0634; J^T (J J^T)^-1 gives 0.0639 (docs/errata.md).
  expectBookValues(report["matrices"]["pseudo_inverse"][1], {0.0639, 1.6345});
}

}  // namespace
}  // namespace redlab::cli::testing
