#pragma once
// The documents and checks the scenario tests share: a complete valid document that the
// warning and error cases each change in one place, and the book's printed precision.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sample_arms.h"

namespace redlab::scenario_test {

/// Expects `actual` to equal the book's `printed` numbers to 4 decimals.
inline void expectPrintedEntries(const Eigen::VectorXd& actual,
                                 const std::vector<double>& printed) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(printed.size()));
  int i = 0;
  for (double value : printed) {
    EXPECT_NEAR(actual[i], value, samples::kPrinted) << "entry " << i + 1;
    ++i;
  }
}

// A complete, valid RRP document; the error cases below each break one thing in it.
inline const char* const kBase = R"({
  "version": 1,
  "name": "base",
  "title": "Base",
  "description": "Every section.",
  "arm": {"name": "RRP", "joints": [
    {"type": "R", "length": 1.0},
    {"type": "R", "length": 0.5},
    {"type": "P", "length": 0.5, "limits": {"lower": -0.3, "upper": 0.3, "buffer": 0.02}}]},
  "task_space": "position",
  "initial_posture": [0.1, 0.2, 0.0],
  "target": [1.5, 0.5],
  "trajectory": {"period": 10, "intervals": 100, "deceleration": 2, "integrator": "euler"},
  "method": {"name": "config", "lambda": 0.1, "main_weights": [1, 1], "damping_weights": [0.1, 0.1, 0.1]},
  "tasks": [{"type": "joint_limits", "w0": 50}, {"type": "obstacles", "weight": 1000, "critical_point": "clamp"}],
  "cost": {"type": "p_norm", "p": 6, "centre": [0, 0, 0], "range": [1, 1, 0.6], "gain": [0, 0, 1], "step_gain": 1},
  "obstacles": [{"centre": [1.2, 0.8], "radius": 0.1, "velocity": [0, 0], "links": [2, 3]}]
})";

/// kBase with its first `from` replaced by `to`; a failure when kBase has no `from`.
inline std::string edited(const std::string& from, const std::string& to) {
  std::string text = kBase;
  const std::size_t at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "the base document has no \"" << from << "\"";
  else
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace redlab::scenario_test
