#pragma once
// When a channel with a rate below the step rate sends: at sim times 0,
// 1/rate, 2/rate, ... (the first step at or after each), at most once a step.
// A reset or restore (time going back) starts the grid again.
namespace pheagle::net {

class SendRate {
 public:
  explicit SendRate(double rate_hz) : period_s_(rate_hz > 0 ? 1.0 / rate_hz : 0) {}
  bool due(double time_s) {
    if (time_s < last_s_) next_s_ = time_s;
    last_s_ = time_s;
    if (time_s + 1e-9 < next_s_) return false;
    next_s_ += period_s_;
    if (next_s_ <= time_s) next_s_ = time_s + period_s_;  // after a stall, do not burst
    return true;
  }

 private:
  double period_s_;
  double next_s_ = 0, last_s_ = 0;
};

}  // namespace pheagle::net
