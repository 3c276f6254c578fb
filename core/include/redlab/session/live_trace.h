#pragma once
/// \file
/// The live trace the plots read: the last few seconds of an arm's state, one sample per
/// frame, in a ring that reuses its samples, so that a full trace allocates nothing per frame.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "redlab/motion/live_step.h"

namespace redlab {

/// One instant of a live trace.
struct TraceSample {
  double time{0.0};
  Eigen::VectorXd q{};
  Eigen::VectorXd jointRates{};
  Eigen::VectorXd x{};
  Eigen::VectorXd velocity{};  ///< Achieved x-dot = J_e q-dot
  double trackingError{0.0};   ///< |x^d - x| over the position components (m)
};

/// Samples no older than `window` seconds before the newest, oldest first.
class LiveTrace {
 public:
  /// Keeps `window` seconds (> 0); room for `expectedSamples` is made at once.
  explicit LiveTrace(double window = 10.0, std::size_t expectedSamples = 0);

  double window() const { return window_; }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  /// Sample i, 0 the oldest; i must be < size().
  const TraceSample& operator[](std::size_t i) const { return ring_[(head_ + i) % ring_.size()]; }
  const TraceSample& front() const { return (*this)[0]; }
  const TraceSample& back() const { return (*this)[count_ - 1]; }

  /// Appends the state after a live step at `time` and drops the samples older than the
  /// window. A dropped sample's vectors are reused, so a steady trace does not allocate.
  void append(double time, const Eigen::VectorXd& q, const LiveStepResult& step);
  /// Drops the samples older than `time` - window (a frame that recorded nothing).
  void dropBefore(double time);
  void clear();

  /// Read-only iteration, oldest first (range-for in the plots and the canvas).
  class const_iterator {
   public:
    const_iterator(const LiveTrace* trace, std::size_t i) : trace_(trace), i_(i) {}
    const TraceSample& operator*() const { return (*trace_)[i_]; }
    const TraceSample* operator->() const { return &(*trace_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator!=(const const_iterator& other) const { return i_ != other.i_; }
    bool operator==(const const_iterator& other) const { return i_ == other.i_; }

   private:
    const LiveTrace* trace_;
    std::size_t i_;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, count_}; }

 private:
  void popFront();

  double window_;
  std::vector<TraceSample> ring_;
  std::size_t head_{0};
  std::size_t count_{0};
};

}  // namespace redlab
