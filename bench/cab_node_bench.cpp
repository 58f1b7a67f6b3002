// The I/O node link on loopback, sim and node in two threads of one process
// with real UDP sockets:
//   BM_NodeRoundTrip100Hz: one exchange every 10 ms; the round trip from the
//     sim's send to its receipt of the node's answer (p50, p99, max).
//     Target (issue 13): p99 < 1 ms.
//   BM_NodeStream1kHz: one outputs datagram every 1 ms; counts datagrams the
//     node did not apply (lost) and any it saw out of order. Target: none.
// Runs 3 s each by default; PHEAGLE_CAB_NODE_SECONDS=60 for the long run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#include "cab/cab_cards.h"
#include "cab/cab_file.h"
#include "cab/io_node.h"
#include "cab/monotonic_clock.h"
#include "cab/node_link.h"

namespace pheagle::cab {
namespace {

double run_seconds() {
  const char* s = std::getenv("PHEAGLE_CAB_NODE_SECONDS");
  return s ? std::atof(s) : 3.0;
}

// The node polls in its own thread, as `pheagle io-node` does (woken by the
// socket, at least every millisecond).
struct NodeThread {
  explicit NodeThread(const CabDefinition& def) : cards(open_sim_cards(def)), node(def, *cards, "127.0.0.1:0") {
    thread = std::thread([this] {
      while (!stop) {
        node.wait(0.001);
        node.poll(monotonic_s());
      }
    });
  }
  ~NodeThread() { finish(); }
  // Stops the node's loop, so its counters can be read without a race.
  void finish() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  std::unique_ptr<CabCards> cards;
  IoNode node;
  std::atomic<bool> stop{false};
  std::thread thread;
};

void sleep_until_s(double t_s) {
  while (monotonic_s() < t_s) std::this_thread::sleep_for(std::chrono::microseconds(50));
}

void BM_NodeRoundTrip100Hz(benchmark::State& state) {
  const CabDefinition def = load_cab_file(default_cab_file());
  for (auto _ : state) {
    NodeThread nt(def);
    NodeLink link(def, "127.0.0.1:" + std::to_string(nt.node.port()), 0.01);
    DaValues volts{};
    std::vector<double> rtt_us;
    const int steps = static_cast<int>(run_seconds() * 100);
    rtt_us.reserve(static_cast<std::size_t>(steps));
    std::uint64_t late = 0;
    double next_s = monotonic_s();
    for (int k = 0; k < steps; ++k) {
      next_s += 0.01;
      link.send_outputs(volts, monotonic_s());
      // Spin on the socket for this step's answer, at most one step.
      while (link.answered() != link.sequence() && monotonic_s() < next_s) {
        link.wait(next_s - monotonic_s());
        link.poll_inputs(monotonic_s());
      }
      if (link.answered() == link.sequence()) {
        rtt_us.push_back(link.last_round_trip_s() * 1e6);
      } else {
        ++late;
      }
      sleep_until_s(next_s);
    }
    std::sort(rtt_us.begin(), rtt_us.end());
    auto pct = [&](double p) { return rtt_us.empty() ? 0.0 : rtt_us[static_cast<std::size_t>(p * static_cast<double>(rtt_us.size() - 1))]; };
    state.counters["exchanges"] = steps;
    state.counters["p50_us"] = pct(0.50);
    state.counters["p99_us"] = pct(0.99);
    state.counters["max_us"] = rtt_us.empty() ? 0.0 : rtt_us.back();
    state.counters["no_answer_in_step"] = static_cast<double>(late);
    state.counters["sim_received"] = static_cast<double>(link.counters().received);
    state.counters["sim_applied"] = static_cast<double>(link.counters().applied);
    state.counters["sim_malformed"] = static_cast<double>(link.counters().malformed);
  }
}
BENCHMARK(BM_NodeRoundTrip100Hz)->Iterations(1)->Unit(benchmark::kSecond);

void BM_NodeStream1kHz(benchmark::State& state) {
  const CabDefinition def = load_cab_file(default_cab_file());
  for (auto _ : state) {
    NodeThread nt(def);
    NodeLink link(def, "127.0.0.1:" + std::to_string(nt.node.port()), 0.001);
    DaValues volts{};
    const int steps = static_cast<int>(run_seconds() * 1000);
    double next_s = monotonic_s();
    for (int k = 0; k < steps; ++k) {
      next_s += 0.001;
      link.send_outputs(volts, monotonic_s());
      link.poll_inputs(monotonic_s());
      sleep_until_s(next_s);
    }
    sleep_until_s(monotonic_s() + 0.02);  // the last datagrams land
    link.poll_inputs(monotonic_s());
    nt.finish();
    const LinkCounters& n = nt.node.counters();
    state.counters["sent"] = steps;
    state.counters["node_received"] = static_cast<double>(n.received);
    state.counters["node_accepted"] = static_cast<double>(n.applied);
    state.counters["lost"] = static_cast<double>(steps) - static_cast<double>(n.received);
    state.counters["out_of_order"] = static_cast<double>(n.stale + n.duplicate);
    state.counters["malformed"] = static_cast<double>(n.malformed);
    state.counters["node_timeouts"] = static_cast<double>(n.timeouts);
    state.counters["sim_stale"] = static_cast<double>(link.counters().stale + link.counters().duplicate);
  }
}
BENCHMARK(BM_NodeStream1kHz)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace pheagle::cab
BENCHMARK_MAIN();
