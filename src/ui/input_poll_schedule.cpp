#include "ui/input_poll_schedule.h"

#include <algorithm>

namespace pheagle {

namespace {
// floor(a / b) for b > 0 and any sign of a.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
}  // namespace

InputPoll plan_input_poll(std::int64_t now_ns, std::int64_t latest_render_ns, std::int64_t tick_due_ns,
                          std::int64_t tick_period_ns, const InputPollTiming& timing) {
  InputPoll p;
  p.poll_at_ns = now_ns;
  if (tick_period_ns <= 0 || latest_render_ns <= now_ns) return p;  // no flight ticking, or no time left
  // The last deadline d on the tick grid with d + budget <= latest render start...
  const std::int64_t k = floor_div(latest_render_ns - timing.tick_budget_ns - tick_due_ns, tick_period_ns);
  const std::int64_t d = tick_due_ns + k * tick_period_ns;
  // ...that can still be read for: lead before it, not in the past.
  if (d - timing.lead_ns >= now_ns) {
    p.poll_at_ns = d - timing.lead_ns;
    p.tick_expected = true;
  } else {
    p.poll_at_ns = latest_render_ns;  // no tick in time: read as late as the frame allows
  }
  return p;
}

std::optional<std::int64_t> SlotTickAlignment::realign(std::int64_t tick_due_ns, std::int64_t tick_period_ns) {
  if (tick_period_ns <= 0) return std::nullopt;
  if (tick_period_ns == period_ns_) {
    const std::int64_t off = ((tick_due_ns - due_ns_) % tick_period_ns + tick_period_ns) % tick_period_ns;
    constexpr std::int64_t kSamePhaseNs = 20'000;  // deadlines are exact; this is only rounding
    if (off < kSamePhaseNs || tick_period_ns - off < kSamePhaseNs) return std::nullopt;
  }
  period_ns_ = tick_period_ns;
  due_ns_ = tick_due_ns;
  return tick_due_ns - timing_.lead_ns - slack_ns_;
}

}  // namespace pheagle
