// One full cab cycle on the simulated cards: 16 A/D conversions (register
// protocol, 2 busy polls each), scaling and smoothing, 29 D/A writes.
// Target (issue 13): <= 20 us.
#include <benchmark/benchmark.h>

#include "cab/cab_cards.h"
#include "cab/cab_cycle.h"
#include "cab/cab_file.h"
#include "cab/sim_cab_cards.h"

namespace pheagle::cab {
namespace {

void BM_CabCycleSimCards(benchmark::State& state) {
  const CabDefinition def = load_cab_file(default_cab_file());
  auto cards = open_sim_cards(def);
  CabCycle cycle(def, 0.01, cards->ad(), cards->da(0), cards->da(1));
  DaValues values = rest_values(def);
  double t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    cards->sim()->set_ad_input(2, 4.0 * (t - static_cast<double>(static_cast<long>(t))) - 2.0);
    values[10] = 100.0 * t;
    benchmark::DoNotOptimize(cycle.run(values).ad_value[2]);
  }
}
BENCHMARK(BM_CabCycleSimCards)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pheagle::cab
BENCHMARK_MAIN();
