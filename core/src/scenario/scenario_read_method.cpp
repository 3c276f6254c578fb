// The "method" section of a scenario file, read as the method catalogue describes it
// (method_description.h): the members are the parameters' file fields, each read within the
// parameter's bound and size.

#include <algorithm>
#include <string>
#include <vector>

#include "redlab/methods/method_description.h"
#include "redlab/methods/velocity_resolver.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {
namespace {

std::string methodKeys() {
  std::string list;
  for (const MethodInfo& info : methodCatalogue())
    list += (list.empty() ? "\"" : ", \"") + std::string(info.key) + "\"";
  return list;
}

void readParameter(const Field& member, const MethodParameter& parameter, int n, int m,
                   ResolverSettings& settings) {
  const bool strict = parameter.bound == ValueBound::Positive;
  if (parameter.size == ParameterSize::Scalar) {
    const double value = parameter.bound == ValueBound::Any ? member.number()
                         : strict                           ? member.numberAbove(0.0)
                                                            : member.numberAtLeast(0.0);
    setScalarParameter(settings, parameter.field, value);
    return;
  }
  const bool perJoint = parameter.size == ParameterSize::PerJoint;
  const int size = perJoint ? n : m;
  const char* entries = perJoint ? "one per joint" : "one per task coordinate";
  listParameter(settings, parameter.field) = parameter.bound == ValueBound::Any
                                                 ? member.vector(size, entries)
                                                 : member.vectorAtLeast(size, 0.0, strict, entries);
}

}  // namespace

ResolverSettings readMethod(const Field& field, int n, int m) {
  const std::vector<const MethodParameter*>& parameters = methodFileParameters();
  std::vector<const char*> allowed{"name"};
  for (const MethodParameter* parameter : parameters) {
    allowed.push_back(parameter->fileField);
    // The error message has always listed the rank tolerance after the two lambdas.
    if (parameter->field == ParameterField::NullSpaceLambda)
      allowed.push_back(kRankToleranceField);
  }
  field.allowOnly(allowed);
  ResolverSettings settings;
  const Field name = field.member("name");
  const auto method = methodFromKey(name.string());
  if (!method)
    name.fail("unknown method \"" + printableKey(name.string()) + "\"; expected one of " +
              methodKeys());
  settings.method = *method;
  const MethodInfo& info = methodInfo(settings.method);
  for (const MethodParameter* shared : parameters)
    if (const auto member = field.optionalMember(shared->fileField))
      readParameter(*member, methodParameterFor(info, *shared), n, m, settings);
  settings.rankTolerance =
      optionalNumberAtLeast(field, kRankToleranceField, 0.0, settings.rankTolerance);
  return settings;
}

}  // namespace redlab::scenario_detail
