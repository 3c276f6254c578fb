// docs/methods.md lists the methods twice, in the architecture table and in the method tables;
// both must name exactly the methods of methodCatalogue(), so that adding one to the catalogue
// without its prose fails here.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "redlab/methods/method_description.h"

namespace redlab {
namespace {

std::string methodsDoc() {
  std::ifstream file(std::string(REDLAB_DOCS_DIR) + "/methods.md");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The first cell of every table row: "Pseudo-inverse (`pinv`)", "`sns`", "Problem 2.6".
std::vector<std::string> firstCells(const std::string& doc) {
  std::vector<std::string> cells;
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0)
      continue;
    const std::size_t end = line.find(" |", 2);
    if (end != std::string::npos)
      cells.push_back(line.substr(2, end - 2));
  }
  return cells;
}

bool endsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// The `key`s between "method catalogue (keys " and the next ':'.
std::vector<std::string> architectureKeys(const std::string& doc) {
  const std::string opening = "method catalogue (keys ";
  const std::size_t start = doc.find(opening);
  if (start == std::string::npos)
    return {};
  const std::size_t end = doc.find(':', start);
  const std::string list = doc.substr(start + opening.size(), end - start - opening.size());
  std::vector<std::string> keys;
  for (std::size_t open = list.find('`'); open != std::string::npos;) {
    const std::size_t close = list.find('`', open + 1);
    keys.push_back(list.substr(open + 1, close - open - 1));
    open = list.find('`', close + 1);
  }
  return keys;
}

TEST(MethodDocs, TheArchitectureTableListsTheCatalogueKeysInOrder) {
  const std::string doc = methodsDoc();
  ASSERT_FALSE(doc.empty()) << "cannot read " << REDLAB_DOCS_DIR << "/methods.md";
  std::vector<std::string> catalogueKeys;
  for (const MethodInfo& info : methodCatalogue())
    catalogueKeys.emplace_back(info.key);
  EXPECT_EQ(architectureKeys(doc), catalogueKeys);
}

// A chapter method's row starts "| Title (`key`) |", a later method's "| `key` |".
TEST(MethodDocs, EveryMethodHasOneRowInTheMethodTables) {
  const std::string doc = methodsDoc();
  ASSERT_FALSE(doc.empty());
  const std::vector<std::string> cells = firstCells(doc);
  for (const MethodInfo& info : methodCatalogue()) {
    const std::string quoted = std::string("`") + info.key + "`";
    std::size_t rows = 0;
    for (const std::string& cell : cells)
      if (cell == quoted || endsWith(cell, "(" + quoted + ")"))
        ++rows;
    EXPECT_EQ(rows, 1u) << info.key;
  }
}

}  // namespace
}  // namespace redlab
