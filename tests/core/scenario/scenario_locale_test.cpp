// A scenario's messages quote the numbers of the file as the file wrote them, with a decimal
// point whatever the locale: formatGiven() formats through formatShortest() (number_format.h).

#include <gtest/gtest.h>

#include <clocale>
#include <iostream>
#include <string>

#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

std::string problemOf(const std::string& text) {
  try {
    parseScenario(text, "<locale>");
  } catch (const ScenarioError& error) {
    return error.problem();
  }
  return "accepted";
}

TEST(ScenarioLocale, MessagesQuoteNumbersWithADecimalPointInAGermanLocale) {
  const std::string file = R"({"version": 1, "name": "n", "arm": "PRR",
    "initial_posture": [0, 0.5, 0.5], "target": [1.25, 0.25], "method": {"name": "dls"},
    "trajectory": {"intervals": 2.5}})";
  EXPECT_EQ(problemOf(file), "expected a whole number, got 2.5");
  const std::string saved = std::setlocale(LC_NUMERIC, nullptr);
  bool german = false;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "de_DE@euro"})
    if (std::setlocale(LC_NUMERIC, name) != nullptr) {
      german = true;
      break;
    }
  const std::string inGerman = problemOf(file);
  std::setlocale(LC_NUMERIC, saved.c_str());
  if (!german)
    std::cout << "[          ] no German C locale installed; read in the C locale only\n";
  EXPECT_EQ(inGerman, "expected a whole number, got 2.5");
}

}  // namespace
}  // namespace redlab
