#pragma once
/// \file
/// The record of a run: one column per recorded instant k = 1 ... N + 1 (column k - 1), every
/// per-step figure of that instant in one column of a single block of doubles.
///
/// One block, because a run of 10^6 steps must cost one allocation, not ten, and a step's
/// figures sit together in memory where the loop writes them and the plots read them. Only
/// what a report, a plot or the CSV shows is kept per step: the task weights W_c (one entry per
/// link-obstacle pair, which made the history grow with N * n * obstacles) are not, since the
/// app resolves them again at the cursor (LabSession::shownRates()).
///
/// A run of sns also keeps, per step, its task scale s and the set of joints it saturated (two
/// more rows); the other methods have no such figures, so their histories do not carry them.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/methods/velocity_resolver.h"

namespace redlab {

class TrajectoryHistory {
 public:
  using ConstRows = Eigen::Block<const Eigen::MatrixXd>;
  using Rows = Eigen::Block<Eigen::MatrixXd>;

  TrajectoryHistory() : block_(valuesPerStep(0, 0), 0) {}
  /// Room for `steps` instants of an n-joint arm in an m-dimensional task space; the values are
  /// unset (the run writes every column it keeps). `recordsSaturation` adds sns's task scale
  /// and saturated joints (n <= 32, one bit each).
  TrajectoryHistory(int n, int m, int steps, bool recordsSaturation = false);

  /// Doubles per recorded instant: t, q, q-dot, x, the planned and the achieved x-dot, the
  /// path deviation, min(m, n) singular values, the active-task bits and the solve status; with
  /// `recordsSaturation` also the task scale and the saturated-joint bits.
  static int valuesPerStep(int n, int m, bool recordsSaturation = false) {
    return 2 * n + 3 * m + std::min(m, n) + 4 + (recordsSaturation ? 2 : 0);
  }
  /// Bytes a history of `steps` instants takes.
  static std::size_t bytesFor(int n, int m, long long steps, bool recordsSaturation = false) {
    return static_cast<std::size_t>(valuesPerStep(n, m, recordsSaturation)) * sizeof(double) *
           static_cast<std::size_t>(steps);
  }

  int steps() const { return static_cast<int>(block_.cols()); }
  int dof() const { return n_; }
  int taskDimension() const { return m_; }

  // Views, one column per instant (rows as documented in TrajectorySample).
  ConstRows time() const { return block_.middleRows(0, 1); }
  ConstRows q() const { return block_.middleRows(qRow(), n_); }
  ConstRows jointRates() const { return block_.middleRows(rateRow(), n_); }
  ConstRows x() const { return block_.middleRows(xRow(), m_); }
  ConstRows plannedVelocity() const { return block_.middleRows(plannedRow(), m_); }
  ConstRows achievedVelocity() const { return block_.middleRows(achievedRow(), m_); }
  ConstRows pathDeviation() const { return block_.middleRows(deviationRow(), 1); }
  ConstRows singularValues() const { return block_.middleRows(sigmaRow(), sigmaCount()); }

  Rows q() { return block_.middleRows(qRow(), n_); }
  Rows jointRates() { return block_.middleRows(rateRow(), n_); }
  Rows x() { return block_.middleRows(xRow(), m_); }
  Rows plannedVelocity() { return block_.middleRows(plannedRow(), m_); }
  Rows achievedVelocity() { return block_.middleRows(achievedRow(), m_); }
  Rows singularValues() { return block_.middleRows(sigmaRow(), sigmaCount()); }

  double time(int k) const { return block_(0, k); }
  double pathDeviation(int k) const { return block_(deviationRow(), k); }
  /// Bit i set: tasks[i] of the problem had an active row (at most 32 tasks are tracked).
  std::uint32_t activeTaskBits(int k) const {
    return static_cast<std::uint32_t>(block_(bitsRow(), k));
  }
  SolveStatus status(int k) const { return static_cast<SolveStatus>(block_(statusRow(), k)); }
  /// True for a run of sns: the columns hold its task scale and saturated joints.
  bool recordsSaturation() const { return recordsSaturation_; }
  /// sns's task scale s at column k (J q-dot = s x-dot); 1 when the history has none.
  double taskScale(int k) const { return recordsSaturation_ ? block_(scaleRow(), k) : 1.0; }
  /// Bit i set: sns held joint i (0-based) at a bound at column k; 0 when the history has none.
  std::uint32_t saturatedJointBits(int k) const {
    return recordsSaturation_ ? static_cast<std::uint32_t>(block_(saturationRow(), k)) : 0u;
  }
  /// Names of the tasks active at column k.
  std::vector<std::string> activeTaskNames(int k) const;

  void setTime(int k, double t) { block_(0, k) = t; }
  void setPathDeviation(int k, double d) { block_(deviationRow(), k) = d; }
  void setActiveTaskBits(int k, std::uint32_t bits) { block_(bitsRow(), k) = bits; }
  void setStatus(int k, SolveStatus status) {
    block_(statusRow(), k) = static_cast<double>(static_cast<int>(status));
  }
  /// Records sns's figures at column k; ignored when the history does not record them.
  void setSaturation(int k, double taskScale, std::uint32_t saturatedBits) {
    if (!recordsSaturation_)
      return;
    block_(scaleRow(), k) = taskScale;
    block_(saturationRow(), k) = saturatedBits;
  }
  /// Keeps the first `steps` columns (after a failure stopped the run).
  void truncate(int steps) { block_.conservativeResize(Eigen::NoChange, steps); }

  /// Names of the problem's tasks, for the bits above.
  std::vector<std::string> taskNames{};

 private:
  int qRow() const { return 1; }
  int rateRow() const { return 1 + n_; }
  int xRow() const { return 1 + 2 * n_; }
  int plannedRow() const { return xRow() + m_; }
  int achievedRow() const { return xRow() + 2 * m_; }
  int deviationRow() const { return xRow() + 3 * m_; }
  int sigmaRow() const { return deviationRow() + 1; }
  int sigmaCount() const { return std::min(m_, n_); }
  int bitsRow() const { return sigmaRow() + sigmaCount(); }
  int statusRow() const { return bitsRow() + 1; }
  int scaleRow() const { return statusRow() + 1; }
  int saturationRow() const { return statusRow() + 2; }

  int n_{0};
  int m_{0};
  bool recordsSaturation_{false};
  Eigen::MatrixXd block_{};  ///< valuesPerStep(n, m, recordsSaturation_) x steps
};

/// sns's figures of a run, summed one recorded column at a time, so that a streamed run (the
/// CLI) and a kept one (the app) report the same numbers.
struct SaturationTally {
  double minTaskScale{1.0};  ///< Smallest task scale s seen (1: the task was never slowed).
  int scaledSteps{0};        ///< Columns with s < 1.
  /// For each joint (0-based), the columns in which it was saturated; empty until add().
  std::vector<int> saturatedSteps{};

  /// Adds column k of a history that records saturation (others add nothing).
  void add(const TrajectoryHistory& history, int k);
};

/// The tally over every column the history keeps.
SaturationTally tallySaturation(const TrajectoryHistory& history);

}  // namespace redlab
