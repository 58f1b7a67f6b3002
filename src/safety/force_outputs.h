#pragma once
// The only caller of the force sinks, and the in-process watchdog.
//
// ForceSafety (safety/force_safety.h) hands each stage output to write(),
// which passes it to every sink under one lock and stamps the time. The
// watchdog, a thread of its own outside the sim loop, wakes every
// `period_s` and, when no fresh command has come for `timeout_s` (50 ms),
// writes zero to every sink and remembers it (take_watchdog_trip()), so a
// hung sim loop cannot leave a force on. A killed process cannot be saved
// from inside: that is the I/O node's watchdog (cab/io_node.h) or a
// hardware one. The destructor stops the watchdog and writes zero.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "safety/force_sink.h"

namespace pheagle::safety {

inline constexpr double kWatchdogTimeoutS = 0.050;

class ForceOutputs {
 public:
  explicit ForceOutputs(double timeout_s = kWatchdogTimeoutS, double period_s = 0.002);
  ~ForceOutputs();
  ForceOutputs(const ForceOutputs&) = delete;
  ForceOutputs& operator=(const ForceOutputs&) = delete;

  void add_sink(ForceSink* sink);  // before start_watchdog(); zeroes it at once
  void start_watchdog();
  // True once after each time the watchdog zeroed the outputs.
  bool take_watchdog_trip() { return tripped_.exchange(false); }
  long watchdog_trips() const { return trips_.load(); }
  double timeout_s() const { return timeout_s_; }

 private:
  friend class ForceSafety;  // the stage's host: the one writer of commands
  void write(const SafeForces& forces);
  void write_zero_locked();
  void watch();

  const double timeout_s_, period_s_;
  std::vector<ForceSink*> sinks_;
  std::mutex lock_;  // sinks are called by one thread at a time
  std::int64_t last_write_ns_ = 0;  // guarded by lock_
  bool zeroed_ = true;              // guarded by lock_: the last thing written was zero
  std::atomic<bool> tripped_{false};
  std::atomic<long> trips_{0};
  std::condition_variable wake_;
  bool stopping_ = false;  // guarded by lock_
  std::thread watchdog_;
};

}  // namespace pheagle::safety
