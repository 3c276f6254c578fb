// The integrators' words (integrator_names.h), which the scenario files and the CLI share.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "redlab/motion/integrator_names.h"

namespace redlab {
namespace {

TEST(IntegratorNames, EveryIntegratorHasOneWordThatNamesItBack) {
  ASSERT_EQ(integratorCatalogue().size(), 2u);
  std::set<std::string> keys;
  for (const IntegratorName& name : integratorCatalogue()) {
    EXPECT_STREQ(integratorKey(name.integrator), name.key);
    EXPECT_EQ(integratorFromKey(name.key), name.integrator);
    keys.insert(name.key);
  }
  EXPECT_EQ(keys.size(), integratorCatalogue().size());
  EXPECT_STREQ(integratorKey(Integrator::Euler), "euler");
  EXPECT_STREQ(integratorKey(Integrator::RungeKutta4), "rk4");
  EXPECT_EQ(integratorCatalogue().front().integrator, Integrator::Euler);
}

TEST(IntegratorNames, UnknownWordsNameNothing) {
  EXPECT_FALSE(integratorFromKey("midpoint").has_value());
  EXPECT_FALSE(integratorFromKey("RK4").has_value());
  EXPECT_FALSE(integratorFromKey("").has_value());
}

}  // namespace
}  // namespace redlab
