// A sim killed with SIGKILL while it drives the cab's force channels
// through the I/O node (cab/io_node.h): the node, in another process from
// the sim, zeroes every force channel once the sim has been silent for
// 50 ms. The sim here is a real forked process sending real outputs
// datagrams on loopback every 10 ms (2.5 V on every D/A channel, the force
// channels included), killed with SIGKILL; the node runs in this process on
// the simulated cards, polled every 0.5 ms, and the time from the kill to
// 0 V on the force channels is measured on the wall clock.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "cab/cab_cards.h"
#include "cab/cab_file.h"
#include "cab/io_node.h"
#include "cab/monotonic_clock.h"
#include "cab/node_datagram.h"
#include "cab/sim_cab_cards.h"
#include "cab/udp_endpoint.h"

namespace pheagle::cab {
namespace {

// The child: a sim that keeps commanding 2.5 V on every channel until killed.
[[noreturn]] void sim_process(std::uint16_t node_port) {
  UdpEndpoint socket("127.0.0.1:0");
  const asio::ip::udp::endpoint to(asio::ip::make_address("127.0.0.1"), node_port);
  std::array<std::uint8_t, node_max_bytes> b{};
  NodeDatagram d;
  d.kind = DatagramKind::outputs;
  d.count = 32;
  d.values.fill(2.5);
  for (std::uint32_t seq = 1;; ++seq) {
    d.sequence = seq;
    socket.send(std::span<const std::uint8_t>(b.data(), encode(d, b)), to);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(NodeSigkill, TheNodeZeroesTheForcesOfAKilledSimWithin50ms) {
  const CabDefinition def = load_cab_file(default_cab_file());
  std::unique_ptr<CabCards> cards = open_sim_cards(def);
  SimCabCards& sim_cards = *cards->sim();
  IoNode node(def, *cards, "127.0.0.1:0");
  std::vector<const DaChannel*> forces;
  for (const DaChannel& ch : def.da_channels)
    if (ch.role == DaRole::force) forces.push_back(&ch);
  ASSERT_EQ(forces.size(), 3u);
  auto force_V = [&](std::size_t i) { return sim_cards.da_output(forces[i]->card, forces[i]->channel); };
  // 0 V on a bipolar card is the nearest code, within one count (4.9 mV on
  // a 12-bit +-10 V card).
  auto on = [&](std::size_t i) { return std::abs(force_V(i)) > 0.005; };
  auto any_force = [&] { return on(0) || on(1) || on(2); };

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) sim_process(node.port());

  // The sim flies: the node applies its force volts.
  const double until = monotonic_s() + 5.0;
  while (!(any_force() && !node.sim_silent()) && monotonic_s() < until) {
    node.wait(0.0005);
    node.poll(monotonic_s());
  }
  ASSERT_TRUE(any_force()) << "the sim's force volts never reached the node";
  for (int k = 0; k < 200; ++k) {  // 100 ms of normal flight first
    node.wait(0.0005);
    node.poll(monotonic_s());
  }
  EXPECT_GT(force_V(0), 2.0);  // 12-bit code of 2.5 V, within a count

  kill(pid, SIGKILL);
  const double killed_s = monotonic_s();
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  double zero_s = -1;
  while (monotonic_s() < killed_s + 0.3) {
    node.wait(0.0005);
    node.poll(monotonic_s());
    if (zero_s < 0 && !any_force()) zero_s = monotonic_s();
  }
  ASSERT_GT(zero_s, 0) << "the forces of a killed sim stayed on";
  EXPECT_FALSE(any_force());  // and stayed at zero
  const double ms = (zero_s - killed_s) * 1e3;
  // Silence counts from the last datagram, up to 10 ms before the kill.
  EXPECT_LE(ms, 50.0 + 5.0) << "zero " << ms << " ms after SIGKILL";
  RecordProperty("zero_after_sigkill_ms", std::to_string(ms));
  std::printf("forces at 0 V %.1f ms after SIGKILL of the sim\n", ms);
}

}  // namespace
}  // namespace pheagle::cab
