#pragma once
// Pacing a periodic loop to absolute deadlines, shared by the batch/real-time
// executive (sim/executive.h) and the flight loop (app/flight_session.h).
//
// Tick k is due at anchor + sum of periods; each period is dt / time_scale
// at the moment it is scheduled, so a time-scale change takes effect from
// the next deadline. After a tick's work, wait() sleeps until the next
// deadline with clock_nanosleep(TIMER_ABSTIME): lateness never accumulates
// into drift. Work that ends after its deadline is an overrun (no sleep: the
// loop runs the next tick at once to catch up); work that ends more than
// `resync_periods` late (a debugger, a suspended laptop) re-anchors the
// deadlines at now and counts a resync, instead of running flat out to catch
// up with wall time that is gone.
//
// Real-time mode also asks for SCHED_FIFO (the step thread must win the CPU
// from software rendering: reference/performance-notes.md measured p99
// lateness 4.2 ms without it, 0.11 ms with it) and sets the timer slack to
// 1 ns (the default 50 us adds to every wake-up), and locks the process's
// resident memory (sim/thread_priority.h); the destructor puts the thread
// back to SCHED_OTHER.
#include <cstdint>

#include "sim/lateness_histogram.h"

namespace pheagle {

struct PaceResult {
  double lateness_us = 0;  // wake-up (after an overrun: the end of the work) minus deadline
  bool overrun = false;    // the work ended after its deadline
  bool resync = false;     // ...by more than resync_periods: deadlines re-anchored
  double drift_ms = 0;     // wall now minus the deadline just passed
};

class RealtimePacer {
 public:
  // `try_fifo`: ask for SCHED_FIFO (warn once when refused).
  RealtimePacer(double dt_s, bool try_fifo, int resync_periods = 10);
  ~RealtimePacer();
  RealtimePacer(const RealtimePacer&) = delete;
  RealtimePacer& operator=(const RealtimePacer&) = delete;

  // Anchors tick 0 at now (call just before the first tick).
  void start();
  // After a tick's work: schedules the next deadline one period (dt /
  // time_scale) on, sleeps to it unless already past, and reports.
  PaceResult wait(double time_scale = 1);

  bool fifo() const { return fifo_; }
  std::int64_t start_ns() const { return start_ns_; }
  std::int64_t deadline_ns() const { return deadline_ns_; }
  long overruns() const { return overruns_; }
  long resyncs() const { return resyncs_; }

 private:
  double dt_s_;
  int resync_periods_;
  bool fifo_ = false;
  std::int64_t start_ns_ = 0, deadline_ns_ = 0;
  long overruns_ = 0, resyncs_ = 0;
};

}  // namespace pheagle
