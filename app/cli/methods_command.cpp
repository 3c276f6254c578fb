#include "cli/methods_command.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/json_text.h"
#include "redlab/methods/velocity_resolver.h"

namespace redlab::cli {
namespace {

std::string padRight(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

}  // namespace

int runMethodsCommand(bool json, std::ostream& out) {
  const std::vector<MethodInfo>& catalogue = methodCatalogue();
  if (json) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const MethodInfo& info : catalogue) {
      nlohmann::ordered_json entry = {
          {"key", info.key}, {"title", info.title}, {"equations", info.equations}};
      nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
      for (const MethodParameter& parameter : info.parameters)
        parameters.push_back(parameter.key);
      entry["parameters"] = std::move(parameters);
      // The methods beyond the chapter name the paper their form comes from.
      if (info.reference[0] != '\0')
        entry["reference"] = info.reference;
      list.push_back(std::move(entry));
    }
    out << jsonText(list);
    return kExitOk;
  }
  std::size_t keyWidth = 0;
  std::size_t titleWidth = 0;
  for (const MethodInfo& info : catalogue) {
    keyWidth = std::max(keyWidth, std::strlen(info.key));
    titleWidth = std::max(titleWidth, std::strlen(info.title));
  }
  for (const MethodInfo& info : catalogue) {
    out << padRight(info.key, keyWidth) << "  " << padRight(info.title, titleWidth) << "  "
        << info.equations;
    if (info.reference[0] != '\0')
      out << "  (" << info.reference << ")";
    out << '\n';
  }
  return kExitOk;
}

}  // namespace redlab::cli
