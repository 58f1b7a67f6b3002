// The force safety stage for three axes, as the 100 Hz step runs it
// (issue 14: feel and safety together <= 5 us a step; the feel's part is
// bench/feel_bench.cpp). Two cases:
//   StageStep        the stage's arithmetic alone (limit, rate limit, ramp-in)
//   ForceSafetyStep  what the force_safety block's update calls: the stage,
//                    the outputs' lock and one sink write, the watchdog running
#include <benchmark/benchmark.h>

#include "safety/force_safety.h"

namespace {

using namespace pheagle::safety;

struct NullSink final : ForceSink {
  double last = 0;
  void write_forces(const SafeForces& f) override { last = f.force_lbf()[0]; }
};

void StageStep(benchmark::State& state) {
  ForceSafetyStage s{ForceLimits{}};
  AxisValues cmd{30, -10, 60};
  for (auto _ : state) {
    cmd[0] = cmd[0] == 30 ? 31 : 30;  // a command that changes
    benchmark::DoNotOptimize(s.step(cmd, 0.01));
  }
}
BENCHMARK(StageStep);

void ForceSafetyStep(benchmark::State& state) {
  NullSink sink;
  ForceSafety f(ForceLimits{}, 0.01, /*wall_clock=*/true);
  f.add_sink(&sink);
  f.start_watchdog();
  for (auto _ : state) benchmark::DoNotOptimize(f.step({30, -10, 60}));
  benchmark::DoNotOptimize(sink.last);
}
BENCHMARK(ForceSafetyStep);

}  // namespace

BENCHMARK_MAIN();
