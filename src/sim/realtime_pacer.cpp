#include "sim/realtime_pacer.h"

#include <sys/prctl.h>

#include <cmath>
#include <mutex>

#include <spdlog/spdlog.h>

#include "sim/thread_priority.h"
#include "sim/wall_clock.h"

namespace pheagle {

RealtimePacer::RealtimePacer(double dt_s, bool try_fifo, int resync_periods)
    : dt_s_(dt_s), resync_periods_(resync_periods) {
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
  if (try_fifo) {
    fifo_ = set_thread_fifo();
    if (!fifo_) spdlog::warn("real time: SCHED_FIFO refused; step timing may suffer while rendering shares the CPU");
    if (!lock_process_memory()) {
      static std::once_flag warned;
      std::call_once(warned, [] { spdlog::warn("real time: memory not locked (mlockall refused); a page fault can stall a step"); });
    }
  }
}

RealtimePacer::~RealtimePacer() {
  if (fifo_) set_thread_normal();
}

void RealtimePacer::start() {
  start_ns_ = monotonic_ns();
  deadline_ns_ = start_ns_;
}

PaceResult RealtimePacer::wait(double time_scale) {
  PaceResult r;
  const auto period_ns = static_cast<std::int64_t>(std::llround(dt_s_ / time_scale * 1e9));
  deadline_ns_ += period_ns;
  const std::int64_t done_ns = monotonic_ns();
  if (done_ns > deadline_ns_) {
    r.overrun = true;
    ++overruns_;
    if (done_ns - deadline_ns_ > resync_periods_ * period_ns) {
      deadline_ns_ = done_ns;
      r.resync = true;
      ++resyncs_;
    }
  } else {
    sleep_until_ns(deadline_ns_);
  }
  const std::int64_t woke_ns = monotonic_ns();
  r.lateness_us = static_cast<double>(woke_ns - deadline_ns_) * 1e-3;
  r.drift_ms = r.lateness_us * 1e-3;
  return r;
}

}  // namespace pheagle
