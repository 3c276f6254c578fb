// docs/scenario-format.md's tasks table lists each task type with its fields, their bounds,
// units and defaults; it must say what taskCatalogue() says, so that a task or a parameter
// added to the catalogue without its documentation fails here, as does a changed default.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "redlab/methods/task_description.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

std::string formatDoc() {
  std::ifstream file(std::string(REDLAB_DOCS_DIR) + "/scenario-format.md");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// One row of the tasks table: the type's key and the cell of its fields.
struct TaskRow {
  std::string key;
  std::string fields;
};

// The rows of the table under "### `tasks`" whose first cell is a quoted key, `"orientation"`.
// Cells are split at " | "; the "\|" between two choices has no space before its bar.
std::vector<TaskRow> taskRows(const std::string& doc) {
  std::vector<TaskRow> rows;
  const std::size_t section = doc.find("### `tasks`");
  if (section == std::string::npos)
    return rows;
  std::istringstream lines(doc.substr(section + 1, doc.find("\n### ", section + 1) - section));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `\"", 0) != 0)
      continue;
    const std::size_t keyEnd = line.find("\"`", 4);
    const std::size_t fieldsStart = line.find(" | ", keyEnd) + 3;
    const std::size_t fieldsEnd = line.find(" | ", fieldsStart);
    rows.push_back({line.substr(4, keyEnd - 4), line.substr(fieldsStart, fieldsEnd - fieldsStart)});
  }
  return rows;
}

// The fields named in a cell (back-quoted words that are not quoted values), each with the
// text that follows it up to the next field.
std::vector<std::pair<std::string, std::string>> fieldSegments(const std::string& cell) {
  std::vector<std::pair<std::string, std::string>> segments;
  for (std::size_t open = cell.find('`'); open != std::string::npos;) {
    const std::size_t close = cell.find('`', open + 1);
    const std::string word = cell.substr(open + 1, close - open - 1);
    if (!word.empty() && word[0] != '"')
      segments.emplace_back(word, "");
    else if (!segments.empty())
      segments.back().second += "`" + word + "`";
    open = cell.find('`', close + 1);
    if (!segments.empty())
      segments.back().second +=
          cell.substr(close + 1, (open == std::string::npos ? cell.size() : open) - close - 1);
  }
  return segments;
}

// How the table writes a parameter's default: (0), (zeros), (all), (`"clamp"`).
std::string documentedDefault(const TaskParameter& parameter) {
  switch (parameter.value) {
    case TaskValue::Number:
      return "(" + formatNumber(parameter.defaultValue) + ")";
    case TaskValue::RowList:
      return parameter.defaultValue == 0.0   ? "(zeros)"
             : parameter.defaultValue == 1.0 ? "(ones)"
                                             : "(all " + formatNumber(parameter.defaultValue) + ")";
    case TaskValue::JointList:
      return "(all)";
    case TaskValue::Choice:
      return std::string("(`\"") + parameter.defaultChoice().key + "\"`)";
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(TaskDocs, TheTasksTableHasOneRowPerCatalogueTaskInOrder) {
  const std::string doc = formatDoc();
  ASSERT_FALSE(doc.empty()) << "cannot read " << REDLAB_DOCS_DIR << "/scenario-format.md";
  std::vector<std::string> documented;
  for (const TaskRow& row : taskRows(doc))
    documented.push_back(row.key);
  std::vector<std::string> catalogued;
  for (const TaskDescription& description : taskCatalogue())
    catalogued.emplace_back(description.key);
  EXPECT_EQ(documented, catalogued);
}

TEST(TaskDocs, EachRowNamesTheParametersWithTheirBoundUnitAndDefault) {
  const std::vector<TaskRow> rows = taskRows(formatDoc());
  for (const TaskDescription& description : taskCatalogue()) {
    const TaskRow* row = nullptr;
    for (const TaskRow& candidate : rows)
      if (candidate.key == description.key)
        row = &candidate;
    ASSERT_NE(row, nullptr) << description.key;
    const auto segments = fieldSegments(row->fields);
    ASSERT_EQ(segments.size(), description.parameters.size()) << row->fields;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const TaskParameter& parameter = description.parameters[i];
      const std::string& text = segments[i].second;
      SCOPED_TRACE(std::string(description.key) + "." + parameter.fileField + ": " + text);
      EXPECT_EQ(segments[i].first, parameter.fileField);
      EXPECT_TRUE(contains(text, documentedDefault(parameter)));
      if (parameter.unit[0] != '\0') {
        EXPECT_TRUE(contains(text, parameter.unit));
      }
      const bool numeric =
          parameter.value == TaskValue::Number || parameter.value == TaskValue::RowList;
      EXPECT_EQ(contains(text, "≥ 0"), numeric && parameter.bound == ValueBound::NonNegative);
      EXPECT_EQ(contains(text, "> 0"), numeric && parameter.bound == ValueBound::Positive);
      for (const TaskChoice& choice : parameter.choices)
        EXPECT_TRUE(contains(text, std::string("`\"") + choice.key + "\"`")) << choice.key;
    }
  }
}

}  // namespace
}  // namespace redlab
