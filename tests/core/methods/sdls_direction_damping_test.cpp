// The damping of each singular direction that methodMatrices() lists for sdls (the
// matrix inspector shows them): on seeded random arms each entry is in [0, 1], the shares it scales
// add up to q-dot when the total is not clamped, and a bound far above the rates damps nothing.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "matrix_assertions.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"

namespace redlab {
namespace {

struct SdlsStep {
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
  Resolution resolution;
  std::vector<LabelledMatrix> matrices;
};

SdlsStep sdlsStep(std::uint32_t seed, int n, double gammaMax) {
  const ArmModel arm = samples::randomArm(seed, n);
  std::mt19937 rng(seed);
  SdlsStep step;
  step.jacobian = endEffectorJacobian(arm, samples::randomPosture(arm, rng), TaskSpace::Position);
  step.taskRate = samples::randomVector(rng, 2, -2.0, 2.0);
  ResolverSettings settings;
  settings.method = Method::SelectivelyDamped;
  settings.gammaMax = gammaMax;
  settings.keepMatrices = true;
  VelocityResolver resolver(settings);
  step.resolution = resolver.resolve(step.jacobian, step.taskRate);
  step.matrices = methodMatrices(settings, step.resolution, step.jacobian, TaskBlock{},
                                 StepInputs{Eigen::VectorXd{}, step.taskRate, Eigen::VectorXd{}});
  return step;
}

TEST(SdlsDirectionDamping, TheDampedSharesAddUpToTheRates) {
  int damped = 0;
  int checkedSums = 0;
  for (int n = 3; n <= 12; ++n) {
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      const SdlsStep step = sdlsStep(seed * 97 + static_cast<std::uint32_t>(n), n, 0.3);
      ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
      const LabelledMatrix* damping = matrixByKey(step.matrices, "direction_damping");
      ASSERT_NE(damping, nullptr);
      const Eigen::VectorXd& bounds = step.resolution.directionBounds;
      ASSERT_EQ(damping->value.size(), bounds.size());
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(step.jacobian,
                                                  Eigen::ComputeThinU | Eigen::ComputeThinV);
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
      for (Eigen::Index i = 0; i < bounds.size(); ++i) {
        const double d = damping->value(i);
        EXPECT_GE(d, 0.0);
        EXPECT_LE(d, 1.0);
        EXPECT_EQ(d == 0.0, !(bounds[i] > 0.0)) << "0 only for a skipped direction";
        damped += d < 1.0 && d > 0.0 ? 1 : 0;
        if (bounds[i] > 0.0) {
          const Eigen::VectorXd share =
              (svd.matrixU().col(i).dot(step.taskRate) / svd.singularValues()[i]) *
              svd.matrixV().col(i);
          // A damped share is held exactly at its bound gamma_i.
          if (d < 1.0) {
            EXPECT_NEAR(d * share.cwiseAbs().maxCoeff(), bounds[i], 1e-9 * (1.0 + bounds[i]));
          }
          sum += d * share;
        }
      }
      if (step.resolution.jointRates.cwiseAbs().maxCoeff() < 0.3 * (1.0 - 1e-9)) {
        EXPECT_TRUE(samples::matricesNear(step.resolution.jointRates, sum, 1e-9));
        ++checkedSums;
      }
    }
  }
  EXPECT_GT(damped, 10) << "gamma_max = 0.3 must damp some directions";
  EXPECT_GT(checkedSums, 10);
}

TEST(SdlsDirectionDamping, AHighBoundDampsNothingAndNoRateMeansNoEntry) {
  const SdlsStep step = sdlsStep(7, 4, 1e6);
  const LabelledMatrix* damping = matrixByKey(step.matrices, "direction_damping");
  ASSERT_NE(damping, nullptr);
  for (Eigen::Index i = 0; i < damping->value.size(); ++i)
    EXPECT_EQ(damping->value(i), 1.0);
  ResolverSettings settings;
  settings.method = Method::SelectivelyDamped;
  const std::vector<LabelledMatrix> withoutRate =
      methodMatrices(settings, step.resolution, step.jacobian, TaskBlock{});
  EXPECT_EQ(matrixByKey(withoutRate, "direction_damping"), nullptr);
  EXPECT_NE(matrixByKey(withoutRate, "direction_bounds"), nullptr);
  EXPECT_NE(matrixByKey(withoutRate, "singular_values"), nullptr);
}

}  // namespace
}  // namespace redlab
