#include "ui/stick_frame_latency.h"

#include <algorithm>

namespace pheagle {

void StickFrameLatency::read(double sample_s) {
  if (sample_s <= newest_read_s_) return;
  newest_read_s_ = sample_s;
  if (pending_ == kPending) {  // nothing shown for kPending frames: forget the oldest
    std::copy(unshown_s_.begin() + 1, unshown_s_.end(), unshown_s_.begin());
    --pending_;
  }
  unshown_s_[static_cast<std::size_t>(pending_++)] = sample_s;
}

void StickFrameLatency::presented(double shown_sample_s, double flight_started_s, double now_s, double clock_s) {
  int shown = 0;
  while (shown < pending_ && unshown_s_[static_cast<std::size_t>(shown)] <= shown_sample_s) {
    const double t = unshown_s_[static_cast<std::size_t>(shown)];
    if (t >= flight_started_s) add((now_s - t) * 1e3, clock_s);
    ++shown;
  }
  std::copy(unshown_s_.begin() + shown, unshown_s_.begin() + pending_, unshown_s_.begin());
  pending_ -= shown;
}

void StickFrameLatency::add(double ms, double clock_s) {
  ++stats_.samples;
  stats_.last_ms = ms;
  stats_.mean_ms += (ms - stats_.mean_ms) / static_cast<double>(stats_.samples);
  if (ms > stats_.max_ms) {
    stats_.max_ms = ms;
    stats_.max_at_s = clock_s;
  }
  hist_.add(ms * 1e3);
}

FrameLatency StickFrameLatency::summary() const {
  FrameLatency l = stats_;
  l.p50_ms = hist_.percentile_us(0.5) * 1e-3;
  l.p99_ms = hist_.percentile_us(0.99) * 1e-3;
  return l;
}

}  // namespace pheagle
