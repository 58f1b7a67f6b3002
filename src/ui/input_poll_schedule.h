#pragma once
// When, inside a display slot, the fly window reads the stick.
//
// A stick sample reaches the screen after three waits: for the next sim tick
// to fly it, for the frame to start drawing, and for the draw itself. Read at
// the slot's start, the sample often missed the tick before the render had
// to begin, so the frame showed the previous sample: one whole frame more
// (27 ms with llvmpipe at 1024x768 beside a busy core, every frame).
// Instead the window reads the stick `lead` before the last tick deadline
// that still leaves time for that tick (`tick_budget`) before the render must
// start; the frame then waits a fraction of a millisecond for the tick and
// shows the sample one render time after reading it. When no tick fits, it
// reads at the latest render start and draws at once: that sample is flown
// by the next tick and shown by the next frame, one render-and-margin later
// than the best case, not a frame later.
//
//   InputPoll p = plan_input_poll(now, pacer.latest_render_start_ns(),
//                                 stats.tick_due_ns, stats.tick_period_ns, lead, budget);
//   sleep_until_ns(p.poll_at_ns); poll(); if (p.tick_expected) wait_for_tick(...);
//
// The display grid is also phase-locked to the tick grid (SlotTickAlignment):
// slots start just before a tick deadline, so in each 50 ms cycle (3 frames,
// 5 ticks at 60 and 100 Hz) the most frames find a tick to read before.
//
// Pure (no clock): tests give it the times.
#include <cstdint>
#include <optional>

namespace pheagle {

struct InputPollTiming {
  std::int64_t lead_ns = 500'000;         // read the stick this long before the tick's deadline
  // From a tick's deadline to its outputs published: wake-up p99 ~90 us plus
  // a few us of step. A later tick only costs that frame the wait for it
  // (never past the pacer's latest render start).
  std::int64_t tick_budget_ns = 300'000;
};

struct InputPoll {
  std::int64_t poll_at_ns = 0;  // read the stick then (never before now)
  bool tick_expected = false;   // a tick flies it before the render must start: wait for it
};

// now_ns: after the slot started. latest_render_ns: the pacer's latest
// render start. tick_due_ns: the deadline of some tick of the running flight
// (the grid: tick_due_ns + k * tick_period_ns); tick_period_ns <= 0 = no
// flight ticking (read now).
InputPoll plan_input_poll(std::int64_t now_ns, std::int64_t latest_render_ns, std::int64_t tick_due_ns,
                          std::int64_t tick_period_ns, const InputPollTiming& timing = {});

// Watches the tick grid a flight reports and says when to move the display
// grid (FramePacer::align_grid_to): a new flight, another period (time
// scale), or a moved phase (the sim re-anchored after a stall).
class SlotTickAlignment {
 public:
  explicit SlotTickAlignment(const InputPollTiming& timing = {}, std::int64_t slack_ns = 200'000)
      : timing_(timing), slack_ns_(slack_ns) {}
  // The point the display grid should pass through: `slack` before the
  // stick read of a tick (its deadline less `lead`), or nothing when the
  // grid already is there or no flight is ticking.
  std::optional<std::int64_t> realign(std::int64_t tick_due_ns, std::int64_t tick_period_ns);

 private:
  InputPollTiming timing_;
  std::int64_t slack_ns_;
  std::int64_t period_ns_ = 0, due_ns_ = 0;
};

}  // namespace pheagle
