#pragma once
/// \file
/// GoogleTest assertions on matrices, for the tests (the benchmarks share sample_arms.h
/// without GoogleTest).

#include <sstream>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "sample_arms.h"

namespace redlab::samples {

/// Succeeds when a and b have the same shape and every entry differs by at most `tolerance`.
inline ::testing::AssertionResult matricesNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                               double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "shapes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  const double error = maxAbs(a - b);
  if (error <= tolerance)
    return ::testing::AssertionSuccess();
  std::ostringstream text;
  text << "max |a - b| = " << error << " > " << tolerance << "\na =\n" << a << "\nb =\n" << b;
  return ::testing::AssertionFailure() << text.str();
}

/// Succeeds when every entry of a is finite and zero.
inline ::testing::AssertionResult allZero(const Eigen::MatrixXd& a) {
  if (a.size() > 0 && !a.allFinite())
    return ::testing::AssertionFailure() << "not finite:\n" << a;
  if (maxAbs(a) != 0.0)
    return ::testing::AssertionFailure() << "not all zero:\n" << a;
  return ::testing::AssertionSuccess();
}

}  // namespace redlab::samples
