#include "sim/signal_mirror.h"

#include <algorithm>

namespace pheagle {

SignalMirror::SignalMirror(std::size_t num_values) {
  for (Frame& f : frames_) f.values.assign(num_values, 0.0);
}

void SignalMirror::publish(const MirrorStatus& status, std::span<const double> values) {
  Frame& f = frames_[write_];
  f.serial = ++serial_;
  f.status = status;
  std::copy_n(values.begin(), std::min(values.size(), f.values.size()), f.values.begin());
  const std::uint8_t prev = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
  write_ = prev & kIndex;
}

const SignalMirror::Frame& SignalMirror::read() {
  if ((middle_.load(std::memory_order_acquire) & kFresh) != 0) {
    const std::uint8_t prev = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = prev & kIndex;
  }
  return frames_[read_];
}

}  // namespace pheagle
