// A diagram of 50 small control blocks (21 gains, 23 sums, a PID, three
// first-order lags, two constants) in one feedback loop, stepped with RK4
// through the real Simulation. Target (issue 3): >= 500,000 steps/s on one
// core here, i.e. about 10 ns per block evaluation (4 evaluations a step).
// items_per_second is steps per second.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "bench_block.h"
#include "sim/diagram.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

using bench::make_block;

std::unique_ptr<Simulation> build_fifty(SolverKind kind) {
  DiagramBuilder b;
  b.add(make_block("constant", "ref", "value = 1.0\n"));
  b.add(make_block("constant", "bias", "value = 0.01\n"));
  b.add(make_block("sum", "err", "signs = \"+-\"\n"));
  b.add(make_block("pid", "pid", "kp = 2.0\nki = 1.0\nkd = 0.05\ntau_d_s = 0.02\ny_min = -50.0\ny_max = 50.0\n"));
  b.connect("err", "u1", "ref.y");
  b.connect("err", "u2", "plant.y");
  b.connect("pid", "u", "err.y");
  std::string prev = "pid.y";
  const int kChain = 21;
  for (int i = 0; i < kChain; ++i) {
    const std::string g = "g" + std::to_string(i), s = "s" + std::to_string(i);
    b.add(make_block("gain", g, "k = 1.0\n"));
    b.add(make_block("sum", s, "signs = \"+-\"\n"));
    b.connect(g, "u", prev);
    b.connect(s, "u1", g + ".y");
    b.connect(s, "u2", "bias.y");
    prev = s + ".y";
  }
  b.add(make_block("sum", "tail", "signs = \"++\"\n"));
  b.add(make_block("low_pass", "act", "tau_s = 0.05\n"));
  b.add(make_block("low_pass", "plant", "tau_s = 1.0\n"));
  b.add(make_block("low_pass", "sensor", "tau_s = 0.02\n"));
  b.connect("tail", "u1", prev);
  b.connect("tail", "u2", "sensor.y");
  b.connect("act", "u", "tail.y");
  b.connect("plant", "u", "act.y");
  b.connect("sensor", "u", "plant.y");
  auto d = b.build(0.01);
  auto sim = std::make_unique<Simulation>(std::move(d), kind);
  sim->initialize();
  return sim;
}

void BM_FiftyBlockDiagram(benchmark::State& state, SolverKind kind) {
  auto sim = build_fifty(kind);
  const int blocks = static_cast<int>(sim->diagram().blocks().size());
  for (auto _ : state) {
    sim->step();
    benchmark::DoNotOptimize(sim->x().data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["blocks"] = blocks;
  // A frozen simulation returns at once: that would be a fake speed.
  if (sim->frozen()) state.SkipWithError("the diagram froze (non-finite state)");
}

BENCHMARK_CAPTURE(BM_FiftyBlockDiagram, rk4, SolverKind::rk4);
BENCHMARK_CAPTURE(BM_FiftyBlockDiagram, euler, SolverKind::euler);

}  // namespace
}  // namespace pheagle

BENCHMARK_MAIN();
