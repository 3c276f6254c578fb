#include "cli/methods_command.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "redlab/velocity_resolver.h"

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
    for (const MethodInfo& info : catalogue)
      list.push_back({{"key", info.key}, {"title", info.title}, {"equations", info.equations}});
    out << list.dump(2) << '\n';
    return kExitOk;
  }
  std::size_t keyWidth = 0;
  std::size_t titleWidth = 0;
  for (const MethodInfo& info : catalogue) {
    keyWidth = std::max(keyWidth, std::strlen(info.key));
    titleWidth = std::max(titleWidth, std::strlen(info.title));
  }
  for (const MethodInfo& info : catalogue)
    out << padRight(info.key, keyWidth) << "  " << padRight(info.title, titleWidth) << "  "
        << info.equations << '\n';
  return kExitOk;
}

}  // namespace redlab::cli
