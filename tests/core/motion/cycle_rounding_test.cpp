// An N for K circle cycles: the rounding up the app applies and the refusal that the file
// reader and the CLI give, which names the multiples of K on either side of N.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

TEST(CycleRounding, IsTheSmallestMultipleOfKNotBelowN) {
  for (int cycles = 1; cycles <= 12; ++cycles) {
    for (long long intervals = 1; intervals <= 300; ++intervals) {
      const long long rounded = roundUpToCycles(intervals, cycles);
      EXPECT_EQ(rounded % cycles, 0) << intervals << " for K = " << cycles;
      EXPECT_GE(rounded, intervals);
      EXPECT_LT(rounded - cycles, intervals) << "not the smallest: " << rounded;
    }
  }
}

TEST(CycleRounding, TheRefusalNamesBothNeighbouringMultiples) {
  for (int cycles = 2; cycles <= 9; ++cycles) {
    for (long long intervals = 1; intervals <= 200; ++intervals) {
      const std::string problem = cyclesMultipleProblem(intervals, cycles);
      if (intervals % cycles == 0) {
        EXPECT_TRUE(problem.empty()) << problem;
        continue;
      }
      const long long below = intervals / cycles * cycles;
      const long long above = below + cycles;
      EXPECT_EQ(problem.rfind("N = " + std::to_string(intervals) + " ", 0), 0u) << problem;
      EXPECT_NE(problem.find("K = " + std::to_string(cycles)), std::string::npos) << problem;
      EXPECT_NE(problem.find(std::to_string(above)), std::string::npos) << problem;
      // Below K the only multiple is above N: no "0 or" is offered.
      if (below > 0)
        EXPECT_NE(problem.find(std::to_string(below) + " or " + std::to_string(above)),
                  std::string::npos)
            << problem;
      else
        EXPECT_EQ(problem.find(" or "), std::string::npos) << problem;
    }
  }
  EXPECT_EQ(cyclesMultipleProblem(1000, 3), "N = 1000 must be a multiple of K = 3: 999 or 1002");
}

TEST(CycleRounding, TheFileReaderRefusesNamingTheNearestMultiples) {
  const std::string file = R"({"version": 1, "name": "cycles", "arm": "PRR",
    "initial_posture": [0, 0.5, 0.5], "method": {"name": "pinv"},
    "path": {"type": "circle", "centre": [0.4, 0.6], "cycles": 3},
    "trajectory": {"intervals": 1000}})";
  try {
    parseScenario(file, "<cycles>");
    FAIL() << "N = 1000 with K = 3 was read";
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("trajectory.intervals: "), std::string::npos) << what;
    EXPECT_NE(what.find(cyclesMultipleProblem(1000, 3)), std::string::npos) << what;
  }
}

TEST(CycleRounding, TheNoteSaysFromWhatToWhat) {
  const std::string note = cyclesRoundingNote(1000, roundUpToCycles(1000, 3), 3);
  EXPECT_NE(note.find("1000"), std::string::npos) << note;
  EXPECT_NE(note.find("1002"), std::string::npos) << note;
  EXPECT_NE(note.find("K = 3"), std::string::npos) << note;
}

}  // namespace
}  // namespace redlab
