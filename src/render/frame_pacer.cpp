#include "render/frame_pacer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim/input_error.h"
#include "sim/wall_clock.h"

namespace pheagle {
namespace {

class MonotonicClock final : public PacerClock {
 public:
  std::int64_t now_ns() override { return monotonic_ns(); }
  void sleep_until_ns(std::int64_t t_ns) override { pheagle::sleep_until_ns(t_ns); }
};

MonotonicClock g_monotonic;

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void FramePacer::check_rate(double rate_hz) {
  if (!(rate_hz > 0 && rate_hz <= 1000))
    throw InputError({}, "display rate_hz", "a rate in (0, 1000] Hz", number(rate_hz));
}

FramePacer::FramePacer(const FramePacerOptions& o, PacerClock* clock)
    : clock_(clock != nullptr ? clock : &g_monotonic), rate_hz_(o.rate_hz) {
  check_rate(o.rate_hz);
  if (!(o.render_margin_ms >= 0 && o.render_margin_ms < 1000))
    throw InputError({}, "display render_margin_ms", "a margin in [0, 1000) ms", number(o.render_margin_ms));
  margin_ns_ = static_cast<std::int64_t>(std::llround(o.render_margin_ms * 1e6));
}

std::int64_t FramePacer::slot_start(std::int64_t k) const {
  // From the slot index, not accumulated: 1e9 / 60 is not a whole number of ns.
  return anchor_ns_ + static_cast<std::int64_t>(std::llround(static_cast<double>(k) * 1e9 / rate_hz_));
}

void FramePacer::align_grid_to(std::int64_t t_ns) {
  pending_align_ = true;
  align_ns_ = t_ns;
}

void FramePacer::set_rate_hz(double rate_hz) {
  check_rate(rate_hz);
  pending_rate_hz_ = rate_hz;
}

std::int64_t FramePacer::wait_for_slot() {
  if (!started_) {
    started_ = true;
    if (pending_rate_hz_ > 0) rate_hz_ = pending_rate_hz_;
    pending_rate_hz_ = 0;
    anchor_ns_ = clock_->now_ns();
    slot_ = 0;
    slot_start_ns_ = anchor_ns_;
    slot_end_ns_ = slot_start(1);
    wake_late_ns_ = 0;
    return slot_start_ns_;
  }
  if (pending_rate_hz_ > 0) {
    // The new grid starts where the old grid's next slot would have.
    anchor_ns_ = slot_start(slot_ + 1);
    slot_ = -1;
    rate_hz_ = pending_rate_hz_;
    pending_rate_hz_ = 0;
  }
  if (pending_align_) {
    // The last frame is presented: the new grid's first point from now on
    // starts the next slot (sooner or later than the old grid's; a frame
    // waits at most one period more, once).
    const std::int64_t now = clock_->now_ns();
    const double period_ns = 1e9 / rate_hz_;
    const double m = std::ceil(static_cast<double>(now - align_ns_) / period_ns);
    anchor_ns_ = align_ns_ + static_cast<std::int64_t>(std::llround(m * period_ns));
    if (anchor_ns_ < now) anchor_ns_ = now;  // rounding
    slot_ = -1;
    pending_align_ = false;
  }
  std::int64_t k = slot_ + 1;
  const std::int64_t now = clock_->now_ns();
  if (now > slot_start(k)) {
    // Late (the last frame ran over, or the loop was held up): take the slot
    // that holds now and start at once; the slots passed get no frame.
    auto held = static_cast<std::int64_t>(std::floor(static_cast<double>(now - anchor_ns_) * rate_hz_ * 1e-9));
    while (slot_start(held + 1) <= now) ++held;
    while (held > k && slot_start(held) > now) --held;
    if (held > k) {
      skipped_ += static_cast<std::uint64_t>(held - k);
      k = held;
    }
  } else {
    clock_->sleep_until_ns(slot_start(k));
  }
  slot_ = k;
  slot_start_ns_ = slot_start(k);
  slot_end_ns_ = slot_start(k + 1);
  wake_late_ns_ = std::max<std::int64_t>(0, clock_->now_ns() - slot_start_ns_);
  return slot_start_ns_;
}

void FramePacer::frame_presented(std::int64_t render_start_ns) {
  const std::int64_t now = clock_->now_ns();
  render_ns_[static_cast<std::size_t>(render_next_)] = std::max<std::int64_t>(0, now - render_start_ns);
  render_next_ = (render_next_ + 1) % kHistory;
  render_count_ = std::min(render_count_ + 1, kHistory);
  ++frames_;
  if (now > slot_end_ns_) ++missed_;
}

std::int64_t FramePacer::render_estimate_ns() const {
  if (render_count_ == 0) return static_cast<std::int64_t>(std::llround(0.5e9 / rate_hz_));  // no history yet: half a slot
  std::int64_t m = 0;
  for (int i = 0; i < render_count_; ++i) m = std::max(m, render_ns_[static_cast<std::size_t>(i)]);
  return m;
}

std::int64_t FramePacer::latest_render_start_ns() const {
  return slot_end_ns_ - render_estimate_ns() - margin_ns_;
}

}  // namespace pheagle
