// The I/O node and its sim side on loopback with real UDP sockets: values
// both ways, dropped malformed datagrams, duplicates, reordering, a silent
// sim (forces to zero within the timeout, measured) and a silent node
// (inceptors held, fault raised within the timeout, measured).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cab/cab_cards.h"
#include "cab/cab_file.h"
#include "cab/channel_math.h"
#include "cab/io_node.h"
#include "cab/monotonic_clock.h"
#include "cab/node_link.h"
#include "cab/sim_cab_cards.h"
#include "support/allocation_counter.h"

namespace pheagle::cab {
namespace {

constexpr double k12_V = 10.0 / 4095.0;
constexpr double k16_V = 10.0 / 65535.0;

struct Loopback {
  CabDefinition def = load_cab_file(default_cab_file());
  std::unique_ptr<CabCards> cards = open_sim_cards(def);
  SimCabCards& sim = *cards->sim();
  IoNode node{def, *cards, "127.0.0.1:0"};
  NodeLink link{def, "127.0.0.1:" + std::to_string(node.port()), 0.01};
  DaValues values = rest_values(def);
  DaValues volts{};

  const DaChannel& da(const char* gauge) const { return def.da_channels[static_cast<std::size_t>(def.da_index(gauge))]; }
  double out_V(const char* gauge) const { return sim.da_output(da(gauge).card, da(gauge).channel); }
  // One exchange: the sim sends, the node answers, the sim reads the answer.
  void exchange() {
    gauge_outputs(def, values, volts);
    link.send_outputs(volts, monotonic_s());
    wait_until([&] { node.poll(monotonic_s()); return node.counters().received > seen_node_; });
    seen_node_ = node.counters().received;
    wait_until([&] { link.poll_inputs(monotonic_s()); return link.counters().received > seen_link_; });
    seen_link_ = link.counters().received;
  }
  template <class F>
  static void wait_until(F done) {
    const double until = monotonic_s() + 1.0;
    while (!done() && monotonic_s() < until) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  std::uint64_t seen_node_ = 0, seen_link_ = 0;
};

// A raw sender standing in for a sim that misbehaves.
struct RawSim {
  explicit RawSim(std::uint16_t node_port)
      : socket("127.0.0.1:0"), to(asio::ip::make_address("127.0.0.1"), node_port) {}
  void send(std::uint32_t sequence, double all_V) {
    NodeDatagram d;
    d.kind = DatagramKind::outputs;
    d.sequence = sequence;
    d.count = 32;
    d.values.fill(all_V);
    std::array<std::uint8_t, node_max_bytes> b{};
    socket.send(std::span<const std::uint8_t>(b.data(), encode(d, b)), to);
  }
  void send_bytes(std::span<const std::uint8_t> bytes) { socket.send(bytes, to); }
  UdpEndpoint socket;
  asio::ip::udp::endpoint to;
};

void settle_node(IoNode& node, std::uint64_t received) {
  Loopback::wait_until([&] { node.poll(monotonic_s()); return node.counters().received >= received; });
}

TEST(IoNodeLoopback, ValuesBothWays) {
  Loopback lb;
  lb.sim.set_ad_input(2, 2.5);
  lb.sim.set_ad_input(7, 2.5);
  lb.values[static_cast<std::size_t>(lb.def.da_index("airspeed"))] = 175.0;  // 1/4: -2.5 V
  lb.values[static_cast<std::size_t>(lb.def.da_index("total_pressure"))] = 7000.0;  // +5 V
  for (int k = 0; k < 3; ++k) lb.exchange();
  EXPECT_NEAR(lb.out_V("airspeed"), -2.5, k16_V);
  EXPECT_NEAR(lb.out_V("total_pressure"), 5.0, k12_V);
  EXPECT_FALSE(lb.node.sim_silent());
  EXPECT_FALSE(lb.link.fault());
  const auto pitch = static_cast<std::size_t>(lb.def.ad_index("pitch_command_nd"));
  const auto roll = static_cast<std::size_t>(lb.def.ad_index("roll_command_nd"));
  EXPECT_NEAR(lb.link.volts()[pitch], 2.5, k12_V);
  // The first reading primes the filter: 0.5, and the roll is negated.
  EXPECT_NEAR(lb.link.values()[pitch], 0.5, k12_V);
  EXPECT_NEAR(lb.link.values()[roll], -0.5, k12_V);
  EXPECT_EQ(lb.link.counters().applied, 3u);
  EXPECT_EQ(lb.node.counters().applied, 3u);
  EXPECT_GT(lb.link.last_round_trip_s(), 0.0);
  EXPECT_LT(lb.link.last_round_trip_s(), 0.5);
}

TEST(IoNodeLoopback, MalformedDatagramsAreDroppedAndCounted) {
  Loopback lb;
  RawSim raw(lb.node.port());
  raw.send(1, 1.0);
  settle_node(lb.node, 1);
  const std::array<std::uint8_t, 5> junk{1, 2, 3, 4, 5};
  raw.send_bytes(junk);
  NodeDatagram d;
  d.kind = DatagramKind::inputs;  // the wrong direction
  d.sequence = 2;
  d.count = 16;
  d.values.fill(-3.0);
  std::array<std::uint8_t, node_max_bytes> b{};
  raw.send_bytes(std::span<const std::uint8_t>(b.data(), encode(d, b)));
  settle_node(lb.node, 3);
  EXPECT_EQ(lb.node.counters().malformed, 2u);
  EXPECT_EQ(lb.node.counters().applied, 1u);
  EXPECT_NEAR(lb.out_V("airspeed"), 1.0, k16_V);
}

TEST(IoNodeLoopback, DuplicatesAndReorderedDatagramsAreNotApplied) {
  Loopback lb;
  RawSim raw(lb.node.port());
  raw.send(5, 2.0);
  settle_node(lb.node, 1);
  raw.send(5, -1.0);  // duplicate sequence, other values
  settle_node(lb.node, 2);
  EXPECT_NEAR(lb.out_V("airspeed"), 2.0, k16_V);
  raw.send(4, -2.0);  // older: arrived out of order
  settle_node(lb.node, 3);
  EXPECT_NEAR(lb.out_V("airspeed"), 2.0, k16_V);
  raw.send(6, 3.0);
  settle_node(lb.node, 4);
  EXPECT_NEAR(lb.out_V("airspeed"), 3.0, k16_V);
  EXPECT_EQ(lb.node.counters().duplicate, 1u);
  EXPECT_EQ(lb.node.counters().stale, 1u);
  EXPECT_EQ(lb.node.counters().applied, 2u);
}

TEST(IoNodeLoopback, LostDatagramsLeaveAGapAndTheNextOneApplies) {
  Loopback lb;
  RawSim raw(lb.node.port());
  raw.send(1, 1.0);
  settle_node(lb.node, 1);
  raw.send(5, -2.0);  // 2, 3 and 4 were lost on the way
  settle_node(lb.node, 2);
  EXPECT_NEAR(lb.out_V("airspeed"), -2.0, k16_V);
  EXPECT_EQ(lb.node.counters().applied, 2u);
  EXPECT_EQ(lb.node.counters().stale + lb.node.counters().duplicate + lb.node.counters().malformed, 0u);
}

TEST(IoNodeLoopback, SilentSimZeroesForcesWithinTheTimeoutAndHoldsGauges) {
  Loopback lb;
  RawSim raw(lb.node.port());
  // A sim commanding 3 V on every channel, forces included, then killed.
  std::uint32_t seq = 0;
  for (int k = 0; k < 10; ++k) {
    raw.send(++seq, 3.0);
    settle_node(lb.node, seq);
  }
  const double last_sent_s = monotonic_s();
  raw.send(++seq, 3.0);
  settle_node(lb.node, seq);
  ASSERT_NEAR(lb.out_V("pitch_force"), 3.0, k12_V);
  double zero_at_s = 0.0;
  while (monotonic_s() - last_sent_s < 0.5) {
    lb.node.poll(monotonic_s());
    if (std::abs(lb.out_V("pitch_force")) < k12_V && std::abs(lb.out_V("yaw_force")) < k12_V &&
        std::abs(lb.out_V("roll_force")) < k12_V) {
      zero_at_s = monotonic_s();
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ASSERT_GT(zero_at_s, 0.0) << "forces never went to zero";
  const double took_s = zero_at_s - last_sent_s;
  RecordProperty("forces_zero_after_ms", std::to_string(took_s * 1e3));
  std::printf("silent sim: forces at 0 V %.1f ms after the last datagram (timeout 50 ms)\n", took_s * 1e3);
  EXPECT_GT(took_s, 0.045);  // not before the timeout
  EXPECT_LT(took_s, 0.050 + 0.005);  // within it plus a poll period and scheduling
  EXPECT_TRUE(lb.node.sim_silent());
  EXPECT_EQ(lb.node.counters().timeouts, 1u);
  EXPECT_NEAR(lb.out_V("airspeed"), 3.0, k16_V);  // gauges hold
  EXPECT_NEAR(lb.out_V("total_pressure"), 3.0, k12_V);
}

TEST(IoNodeLoopback, SilentNodeHoldsInceptorsAndRaisesTheFault) {
  Loopback lb;
  lb.sim.set_ad_input(2, 4.0);
  for (int k = 0; k < 5; ++k) lb.exchange();
  ASSERT_FALSE(lb.link.fault());
  const auto pitch = static_cast<std::size_t>(lb.def.ad_index("pitch_command_nd"));
  const double held = lb.link.values()[pitch];
  const double last_heard_s = monotonic_s();
  lb.sim.set_ad_input(2, -4.0);  // the node would read this, but it is silent now
  double fault_at_s = 0.0;
  while (monotonic_s() - last_heard_s < 0.5) {
    lb.link.send_outputs(lb.volts, monotonic_s());
    lb.link.poll_inputs(monotonic_s());
    if (lb.link.fault()) {
      fault_at_s = monotonic_s();
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ASSERT_GT(fault_at_s, 0.0);
  const double took_s = fault_at_s - last_heard_s;
  std::printf("silent node: fault raised %.1f ms after the last reply (timeout 50 ms)\n", took_s * 1e3);
  EXPECT_GT(took_s, 0.045);
  EXPECT_LT(took_s, 0.055);
  EXPECT_DOUBLE_EQ(lb.link.values()[pitch], held);
  EXPECT_EQ(lb.link.counters().timeouts, 1u);
  // The node speaks again: the link recovers.
  lb.seen_node_ = lb.node.counters().received;  // what the silent period left waiting
  for (int k = 0; k < 3; ++k) lb.exchange();
  EXPECT_FALSE(lb.link.fault());
}

TEST(IoNodeLoopback, AnExchangeAllocatesNothing) {
  Loopback lb;
  lb.exchange();
  pheagle::testing::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) lb.exchange();
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace pheagle::cab
