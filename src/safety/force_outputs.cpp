#include "safety/force_outputs.h"

#include <chrono>

#include "sim/wall_clock.h"

namespace pheagle::safety {

ForceOutputs::ForceOutputs(double timeout_s, double period_s) : timeout_s_(timeout_s), period_s_(period_s) {}

ForceOutputs::~ForceOutputs() {
  {
    std::lock_guard<std::mutex> g(lock_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (watchdog_.joinable()) watchdog_.join();
  std::lock_guard<std::mutex> g(lock_);
  write_zero_locked();
}

void ForceOutputs::add_sink(ForceSink* sink) {
  std::lock_guard<std::mutex> g(lock_);
  sinks_.push_back(sink);
  sink->write_forces(SafeForces::zero());
}

void ForceOutputs::start_watchdog() {
  {
    std::lock_guard<std::mutex> g(lock_);
    last_write_ns_ = monotonic_ns();
  }
  if (!watchdog_.joinable()) watchdog_ = std::thread([this] { watch(); });
}

void ForceOutputs::write(const SafeForces& forces) {
  std::lock_guard<std::mutex> g(lock_);
  for (ForceSink* s : sinks_) s->write_forces(forces);
  last_write_ns_ = monotonic_ns();
  zeroed_ = forces.is_zero();
}

void ForceOutputs::write_zero_locked() {
  const SafeForces zero = SafeForces::zero();
  for (ForceSink* s : sinks_) s->write_forces(zero);
  zeroed_ = true;
}

void ForceOutputs::watch() {
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(period_s_ * 1e9));
  const auto timeout_ns = static_cast<std::int64_t>(timeout_s_ * 1e9);
  std::unique_lock<std::mutex> g(lock_);
  while (!stopping_) {
    wake_.wait_for(g, period, [this] { return stopping_; });
    if (stopping_) break;
    if (!zeroed_ && monotonic_ns() - last_write_ns_ > timeout_ns) {
      write_zero_locked();
      trips_.fetch_add(1);
      tripped_.store(true);
    }
  }
}

}  // namespace pheagle::safety
