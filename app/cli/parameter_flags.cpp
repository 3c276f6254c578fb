#include "cli/parameter_flags.h"

#include <stdexcept>

#include "redlab/methods/method_description.h"
#include "redlab/text/number_format.h"

namespace redlab::cli {
namespace {

// The default of the parameter kept in `field`, as the catalogue gives it.
std::string catalogueDefault(ParameterField field) {
  const MethodParameter* parameter = catalogueParameter(field);
  if (!parameter)
    throw std::invalid_argument("no method reads this parameter");
  return formatNumber(parameter->defaultValue);
}

}  // namespace

const std::vector<ParameterFlag>& parameterFlags() {
  static const std::vector<ParameterFlag> flags = {
      {"lambda", "NUMBER", "a damping factor"},
      {"gamma-max", "NUMBER", "a bound gamma_max"},
      {"qdot-max", "LIST", "joint-rate bounds"},
      {"we", "LIST", "W_e"},
      {"wc", "LIST", "W_c"},
      {"wv", "LIST", "W_v"},
      {"v", "LIST", "a secondary vector v", /*afterTaskFlags=*/true},
  };
  return flags;
}

std::string methodsReading(const std::string& key) {
  std::string keys;
  for (const MethodInfo& info : methodCatalogue())
    if (info.parameter(key))
      keys += (keys.empty() ? "" : ", ") + std::string(info.key);
  return keys;
}

std::string parameterFlagHelp(const std::string& key) {
  if (key == "lambda")
    return "Damping factor >= 0 (dls: default " + catalogueDefault(ParameterField::Lambda) +
           "; nullspace: default " + catalogueDefault(ParameterField::NullSpaceLambda) +
           ", >0 selects Eq. 2.96; priority and srpriority: default " +
           catalogueDefault(ParameterField::PriorityLambda) +
           "; priority with --extra joints gives a rounding-dependent answer at 0, so use "
           "lambda > 0 there)";
  const std::string readers = methodsReading(key) + ": ";
  if (key == "gamma-max")
    return readers + "bound gamma_max > 0 on max |q-dot_j| (default " +
           catalogueDefault(ParameterField::GammaMax) + ", i.e. pi/4)";
  if (key == "qdot-max")
    return readers + "joint-rate bounds, n entries > 0, -qdot_max <= q-dot <= qdot_max (default " +
           catalogueDefault(ParameterField::RateBounds) + " each)";
  if (key == "we")
    return readers + "diag(W_e), m entries > 0 (default ones)";
  if (key == "wc")
    return readers + "diag(W_c), one per additional-task row, >= 0 (default ones)";
  if (key == "wv")
    return readers + "diag(W_v), n entries >= 0 (default " +
           catalogueDefault(ParameterField::DampingWeights) + ")";
  if (key == "v")
    return readers + "secondary vector v, n entries (default zeros)";
  throw std::invalid_argument("no parameter flag --" + key);
}

}  // namespace redlab::cli
