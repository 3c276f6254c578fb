#include "redlab/motion/integrator_names.h"

namespace redlab {

const std::vector<IntegratorName>& integratorCatalogue() {
  static const std::vector<IntegratorName> catalogue = {{Integrator::Euler, "euler"},
                                                        {Integrator::RungeKutta4, "rk4"}};
  return catalogue;
}

const char* integratorKey(Integrator integrator) {
  for (const IntegratorName& name : integratorCatalogue())
    if (name.integrator == integrator)
      return name.key;
  return "?";
}

std::optional<Integrator> integratorFromKey(const std::string& key) {
  for (const IntegratorName& name : integratorCatalogue())
    if (key == name.key)
      return name.integrator;
  return std::nullopt;
}

}  // namespace redlab
