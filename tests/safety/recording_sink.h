#pragma once
// A force sink that keeps what reached it and when (monotonic), for the
// tests: the watchdog writes from its own thread, so it locks.
#include <mutex>
#include <vector>

#include "safety/force_sink.h"
#include "sim/wall_clock.h"

namespace pheagle::safety::test {

inline bool all_zero_of(const AxisValues& f) { return f[0] == 0 && f[1] == 0 && f[2] == 0; }

struct SinkWrite {
  std::int64_t at_ns;
  AxisValues f_lbf;
};

class RecordingSink final : public ForceSink {
 public:
  void write_forces(const SafeForces& f) override {
    std::lock_guard<std::mutex> g(lock_);
    writes_.push_back({monotonic_ns(), f.force_lbf()});
  }
  std::vector<SinkWrite> writes() const {
    std::lock_guard<std::mutex> g(lock_);
    return writes_;
  }

 private:
  mutable std::mutex lock_;
  std::vector<SinkWrite> writes_;
};

}  // namespace pheagle::safety::test
