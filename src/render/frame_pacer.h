#pragma once
// Paces a display loop to a display rate (60 Hz by default) with
// absolute-deadline sleeps, so the window draws at the rate a monitor shows
// instead of as fast as llvmpipe can (which takes CPU from the rest of the
// machine and leaves the frame period unknown). Xvfb and many software GL
// setups have no vsync; this is the vsync.
//
// Frame slots lie on a fixed grid: slot k spans [anchor + k P, anchor +
// (k+1) P), P = 1 / rate, computed from k (never accumulated), so the grid
// does not drift. wait_for_slot() sleeps to the start of the next slot. A
// frame presented after the end of its slot is a missed deadline; the slots
// it ran over get no frame (skipped) and the loop waits for the next slot on
// the same grid: no burst of frames to catch up.
//
// The loop may wait for data after a slot starts (the fly window waits for
// the sim tick that carries the stick sample it just took) but must leave
// time to draw: latest_render_start_ns() is the slot end less the longest
// render time of the recent frames and a margin.
//
//   FramePacer pacer(FramePacerOptions{});      // 60 Hz
//   while (running) {
//     pacer.wait_for_slot();                     // sleeps to the slot start
//     poll_input();
//     wait_for_tick(/*until=*/pacer.latest_render_start_ns());
//     const std::int64_t t = monotonic_ns();
//     draw(); present();
//     pacer.frame_presented(t);                  // render time, missed deadlines
//   }
//
// With a real vsync (swap interval 1 on a monitor) the swap already paces;
// set the rate a little above the monitor's, or run without a pacer.
// No allocation after construction; one thread uses a pacer.
#include <array>
#include <cstdint>

namespace pheagle {

// The clock a pacer reads and sleeps on: CLOCK_MONOTONIC (sim/wall_clock.h)
// unless a test gives its own.
class PacerClock {
 public:
  virtual ~PacerClock() = default;
  virtual std::int64_t now_ns() = 0;
  virtual void sleep_until_ns(std::int64_t t_ns) = 0;
};

struct FramePacerOptions {
  double rate_hz = 60;           // display rate; (0, 1000]
  double render_margin_ms = 1.0; // kept free between the render estimate and the slot end
};

class FramePacer {
 public:
  // Throws InputError when rate_hz is outside (0, 1000] or the margin is
  // negative. clock: null = the monotonic clock; else it must outlive the pacer.
  explicit FramePacer(const FramePacerOptions& options, PacerClock* clock = nullptr);

  // Sleeps until the next slot starts and returns its start time (ns). The
  // first call anchors slot 0 at now and does not sleep.
  std::int64_t wait_for_slot();
  // After the frame is presented; render_start_ns is when drawing began.
  // Records the render time; a frame presented after its slot end counts
  // as a missed deadline.
  void frame_presented(std::int64_t render_start_ns);

  std::int64_t slot_start_ns() const { return slot_start_ns_; }
  std::int64_t slot_end_ns() const { return slot_end_ns_; }
  // Stop waiting for data by then to still present within the slot.
  std::int64_t latest_render_start_ns() const;
  // The longest render time (start to present) of the last kHistory frames.
  std::int64_t render_estimate_ns() const;

  // Changes the rate from the next slot on (the grid re-anchors there).
  // Throws InputError like the constructor.
  void set_rate_hz(double rate_hz);
  double rate_hz() const { return rate_hz_; }
  // Moves the grid, from the next slot on, to pass through t_ns (slots at
  // t_ns + m / rate): the next wait_for_slot() sleeps to the first such
  // point from its call on (at most one period). The fly window puts slot
  // starts just before sim ticks.
  void align_grid_to(std::int64_t t_ns);
  double period_s() const { return 1.0 / rate_hz_; }

  std::uint64_t frames() const { return frames_; }            // frames presented
  std::uint64_t missed() const { return missed_; }            // presented after their slot end
  std::uint64_t skipped_slots() const { return skipped_; }    // slots that got no frame
  // How late wait_for_slot() woke after the slot start, the last time (ns).
  std::int64_t last_wake_lateness_ns() const { return wake_late_ns_; }

  static constexpr int kHistory = 32;

 private:
  std::int64_t slot_start(std::int64_t k) const;
  static void check_rate(double rate_hz);

  PacerClock* clock_;
  double rate_hz_;
  std::int64_t margin_ns_;
  bool started_ = false;
  std::int64_t anchor_ns_ = 0;  // start of slot 0 of the current grid
  std::int64_t slot_ = -1;      // index of the current slot on the grid
  std::int64_t slot_start_ns_ = 0, slot_end_ns_ = 0;
  double pending_rate_hz_ = 0;  // set_rate_hz takes effect at the next slot
  bool pending_align_ = false;  // align_grid_to takes effect at the next slot
  std::int64_t align_ns_ = 0;
  std::uint64_t frames_ = 0, missed_ = 0, skipped_ = 0;
  std::int64_t wake_late_ns_ = 0;
  std::array<std::int64_t, kHistory> render_ns_{};
  int render_count_ = 0, render_next_ = 0;
};

}  // namespace pheagle
