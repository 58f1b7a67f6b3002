#pragma once
// Stick-to-frame delay: from each stick reading to the first presented
// frame that shows it.
//
// A frame shows the outputs of one sim tick, and a tick carries the time of
// the newest stick reading it flew. Every reading taken at or before that
// time and not yet shown is shown by this frame: the one the tick flew, and
// any older one a newer reading overtook before a tick came (the newer one
// carries the stick's later position, so the older movement is on screen
// now too). Counting only the reading the tick names would leave those out
// and report less delay than the pilot gets.
//
// Readings taken before the flight began (set-up time, not the loop's) and
// readings no tick will fly (paused, frozen: drop_unshown()) are not timed.
// No allocation; one thread.
#include <array>

#include "sim/lateness_histogram.h"

namespace pheagle {

struct FrameLatency {
  long samples = 0;
  double last_ms = 0, mean_ms = 0, max_ms = 0;
  double p50_ms = 0, p99_ms = 0;  // to 0.1 ms
  double max_at_s = 0;            // when the worst came (the caller's clock: seconds since the window opened)
};

class StickFrameLatency {
 public:
  static constexpr int kPending = 8;  // readings waiting for a frame; older ones are dropped untimed

  // The window read the stick; sample_s is the reading's monotonic time
  // (repeats of the last one are ignored).
  void read(double sample_s);
  // No tick will fly the readings taken so far.
  void drop_unshown() { pending_ = 0; }
  // A frame was presented at now_s from a tick that flew the reading taken
  // at shown_sample_s, in a flight that began at flight_started_s.
  // clock_s: when, on the caller's clock, for max_at_s.
  void presented(double shown_sample_s, double flight_started_s, double now_s, double clock_s);

  FrameLatency summary() const;

 private:
  void add(double ms, double clock_s);

  std::array<double, kPending> unshown_s_{};  // oldest first
  int pending_ = 0;
  double newest_read_s_ = 0;
  FrameLatency stats_;
  LatenessHistogram hist_{100, 2000};  // 0.1 ms bins to 200 ms
};

}  // namespace pheagle
