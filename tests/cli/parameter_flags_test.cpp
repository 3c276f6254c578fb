// The parameter flags of `rates` are the method catalogue's parameters: one flag per key, none
// the catalogue does not know, and each help line names the methods that read it.

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "cli/parameter_flags.h"
#include "redlab/methods/method_description.h"

namespace redlab::cli {
namespace {

TEST(ParameterFlags, OneFlagPerCatalogueParameterKey) {
  std::set<std::string> catalogueKeys;
  for (const MethodInfo& info : methodCatalogue())
    for (const MethodParameter& parameter : info.parameters)
      catalogueKeys.insert(parameter.key);
  std::set<std::string> flagKeys;
  for (const ParameterFlag& flag : parameterFlags()) {
    EXPECT_TRUE(flagKeys.insert(flag.key).second) << flag.key << " is listed twice";
    EXPECT_FALSE(std::string(flag.noun).empty()) << flag.key;
  }
  EXPECT_EQ(flagKeys, catalogueKeys);
}

TEST(ParameterFlags, EveryHelpLineNamesTheMethodsThatReadTheFlag) {
  for (const ParameterFlag& flag : parameterFlags()) {
    SCOPED_TRACE(flag.key);
    const std::string help = parameterFlagHelp(flag.key);
    for (const MethodInfo& info : methodCatalogue())
      if (info.parameter(flag.key))
        EXPECT_NE(help.find(info.key), std::string::npos) << help;
  }
  EXPECT_EQ(methodsReading("gamma-max"), "sdls");
  EXPECT_EQ(methodsReading("lambda"), "nullspace, dls, priority, srpriority");
  EXPECT_THROW(parameterFlagHelp("bogus"), std::invalid_argument);
}

}  // namespace
}  // namespace redlab::cli
