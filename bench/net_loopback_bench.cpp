// The visual channel on loopback (issue 16's numbers): state to a listening
// view, encode + send + receive + decode, p99 < 1 ms; and a 1 kHz stream
// with no datagram lost. The 1 kHz run lasts PHEAGLE_NET_BENCH_SECONDS
// (default 5 s; the figure is 60 s). Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#include "net/dis_entity_state.h"
#include "net/fg_net_fdm.h"
#include "net/udp.h"
#include "net/visual_stream.h"

namespace {

using namespace pheagle::net;
using Clock = std::chrono::steady_clock;

double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

void report_latency(benchmark::State& state, const std::vector<double>& latency_s) {
  state.counters["p50_us"] = percentile(latency_s, 0.50) * 1e6;
  state.counters["p99_us"] = percentile(latency_s, 0.99) * 1e6;
  state.counters["max_us"] = percentile(latency_s, 1.0) * 1e6;
}

// One state, sender to view and decoded, timed per datagram.
void BM_VisualLoopbackRoundTrip(benchmark::State& state) {
  UdpReceiver rx("127.0.0.1:0");
  UdpSender tx("127.0.0.1:" + std::to_string(rx.port()));
  VisualStreamFilter view;
  std::array<std::byte, kVisualDatagramBytes> buf{};
  std::vector<double> latency_s;
  latency_s.reserve(1 << 20);
  VisualDatagram d;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    ++d.sequence;
    d.state.time_s = 0.001 * d.sequence;
    encode_visual(d, buf);
    tx.send(buf);
    while (drain_into(rx, view, 0.0) == 0) {
    }
    latency_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  if (view.newest().sequence != d.sequence) state.SkipWithError("the view did not get the newest state");
  report_latency(state, latency_s);
  state.counters["lost"] = static_cast<double>(view.counts().skipped);
}
BENCHMARK(BM_VisualLoopbackRoundTrip);

// A sender thread paced at 1 kHz; the view polls as a render loop would.
void BM_Visual1kHzStream(benchmark::State& state) {
  const char* env = std::getenv("PHEAGLE_NET_BENCH_SECONDS");
  const double seconds = env ? std::atof(env) : 5.0;
  const auto n = static_cast<std::uint32_t>(seconds * 1000);
  for (auto _ : state) {
    UdpReceiver rx("127.0.0.1:0");
    UdpSender tx("127.0.0.1:" + std::to_string(rx.port()));
    VisualStreamFilter view;
    std::vector<double> latency_s;
    latency_s.reserve(n);
    std::atomic<bool> done{false};
    std::thread sender([&] {
      std::array<std::byte, kVisualDatagramBytes> buf{};
      VisualDatagram d;
      const auto start = Clock::now();
      for (std::uint32_t i = 1; i <= n; ++i) {
        std::this_thread::sleep_until(start + std::chrono::microseconds(1000) * i);
        d.sequence = i;
        d.state.time_s = now_s();  // the send time, for latency
        encode_visual(d, buf);
        tx.send(buf);
      }
      done = true;
    });
    std::uint64_t accepted = 0;
    auto quiet_since = Clock::now();
    while (true) {
      if (auto datagram = rx.poll()) {
        if (view.offer(*datagram, 0.0) == VisualStreamFilter::Verdict::accepted) {
          latency_s.push_back(now_s() - view.newest().state.time_s);
          ++accepted;
        }
        quiet_since = Clock::now();
        continue;
      }
      if (done && Clock::now() - quiet_since > std::chrono::milliseconds(100)) break;
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    sender.join();
    state.counters["sent"] = n;
    state.counters["received"] = static_cast<double>(accepted);
    state.counters["lost"] = static_cast<double>(n - accepted);
    state.counters["late_or_dup"] = static_cast<double>(view.counts().late + view.counts().duplicate);
    state.counters["send_dropped"] = static_cast<double>(tx.counts().send_dropped);
    report_latency(state, latency_s);
  }
}
BENCHMARK(BM_Visual1kHzStream)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

void BM_EncodeVisual(benchmark::State& state) {
  std::array<std::byte, kVisualDatagramBytes> buf{};
  VisualDatagram d;
  for (auto _ : state) {
    ++d.sequence;
    benchmark::DoNotOptimize(encode_visual(d, buf));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeVisual);

void BM_EncodeDecodeFgNetFdmV25(benchmark::State& state) {
  std::array<std::byte, kFgNetFdmV25Bytes> buf{};
  FgNetFdm f, back;
  for (auto _ : state) {
    f.altitude_m += 1;
    encode_fg_net_fdm(f, FgNetFdmVersion::v25, buf);
    benchmark::DoNotOptimize(decode_fg_net_fdm(buf, FgNetFdmVersion::v25, back));
  }
}
BENCHMARK(BM_EncodeDecodeFgNetFdmV25);

void BM_EncodeDecodeEntityState(benchmark::State& state) {
  std::array<std::byte, kEntityStatePduBytes> buf{};
  EntityStatePdu p, back;
  for (auto _ : state) {
    p.location_ecef_m[0] += 1;
    encode_entity_state(p, buf);
    benchmark::DoNotOptimize(decode_entity_state(buf, back));
  }
}
BENCHMARK(BM_EncodeDecodeEntityState);

}  // namespace

BENCHMARK_MAIN();
