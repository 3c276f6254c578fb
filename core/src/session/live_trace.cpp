#include "redlab/session/live_trace.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace redlab {

LiveTrace::LiveTrace(double window, std::size_t expectedSamples) : window_(window) {
  if (!(window > 0.0))
    throw std::invalid_argument("live trace: the window must be a number > 0 s");
  ring_.resize(std::max<std::size_t>(expectedSamples, 1));
}

void LiveTrace::popFront() {
  head_ = (head_ + 1) % ring_.size();
  --count_;
}

void LiveTrace::dropBefore(double time) {
  const double oldest = time - window_;
  while (count_ > 0 && front().time < oldest)
    popFront();
}

void LiveTrace::append(double time, const Eigen::VectorXd& q, const LiveStepResult& step) {
  dropBefore(time);
  if (count_ == ring_.size()) {
    // More samples fit the window than the ring was made for (a shorter frame): grow once,
    // moving the samples so that the oldest is first again.
    std::vector<TraceSample> grown(2 * ring_.size());
    for (std::size_t i = 0; i < count_; ++i)
      grown[i] = std::move(ring_[(head_ + i) % ring_.size()]);
    ring_ = std::move(grown);
    head_ = 0;
  }
  TraceSample& sample = ring_[(head_ + count_) % ring_.size()];
  ++count_;
  sample.time = time;
  sample.q = q;
  sample.jointRates = step.jointRates;
  sample.x = step.x;
  if (step.rates.jacobian.cols() == sample.jointRates.size()) {
    sample.velocity.resize(step.rates.jacobian.rows());
    sample.velocity.noalias() = step.rates.jacobian * sample.jointRates;
  } else {
    sample.velocity.setZero(sample.x.size());
  }
  sample.trackingError = step.error.size() >= 2 ? step.error.head<2>().norm() : 0.0;
}

void LiveTrace::clear() {
  head_ = 0;
  count_ = 0;
}

}  // namespace redlab
