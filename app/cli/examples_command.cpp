#include "cli/examples_command.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/json_text.h"
#include "redlab/scenario/scenario.h"

namespace redlab::cli {
namespace {

struct ExampleEntry {
  std::string name;  // the file's stem: what `run NAME` resolves to this file
  std::string file;
  std::string title;
  std::string error;  // why the file does not load; empty when it does
};

std::vector<ExampleEntry> listExamples() {
  std::vector<ExampleEntry> entries;
  for (const std::string& file : listScenarioFiles()) {
    ExampleEntry entry{std::filesystem::path(file).stem().string(), file, "", ""};
    try {
      entry.title = loadScenarioFile(file).title;
    } catch (const ScenarioError& error) {
      entry.error = error.what();
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace

int runExamplesCommand(bool json, std::ostream& out) {
  const std::vector<ExampleEntry> entries = listExamples();
  if (json) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const ExampleEntry& entry : entries) {
      nlohmann::ordered_json item{
          {"name", entry.name}, {"title", entry.title}, {"file", entry.file}};
      if (!entry.error.empty())
        item["error"] = entry.error;
      list.push_back(std::move(item));
    }
    out << jsonText(list);
    return kExitOk;
  }
  std::size_t width = 0;
  for (const ExampleEntry& entry : entries)
    width = std::max(width, entry.name.size());
  for (const ExampleEntry& entry : entries)
    out << entry.name << std::string(width - entry.name.size() + 2, ' ')
        << (entry.error.empty() ? entry.title : "cannot load: " + entry.error) << '\n';
  if (entries.empty()) {
    std::string looked;
    for (const std::string& directory : scenarioSearchPaths())
      looked += (looked.empty() ? "" : ", ") + directory;
    out << "no scenario files in " << (looked.empty() ? "any directory" : looked)
        << " (set REDLAB_SCENARIOS to search other directories)\n";
  }
  return kExitOk;
}

}  // namespace redlab::cli
