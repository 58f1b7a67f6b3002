// Real sockets on 127.0.0.1: what a view's listener does with loss,
// duplication, reordering, garbage, truncated and oversized datagrams.
#include "net/loopback.h"
#include "net/udp.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <thread>
#include <vector>

#include "net/fg_net_fdm.h"
#include "net/visual_stream.h"

namespace pheagle::net {
namespace {

using namespace std::chrono_literals;
using test::drain_until;
using test::loopback_to;

std::vector<std::byte> visual(std::uint32_t seq) {
  VisualDatagram d;
  d.sequence = seq;
  d.state.time_s = 0.01 * seq;
  d.state.north_ft = 100.0 * seq;
  std::vector<std::byte> b(kVisualDatagramBytes);
  encode_visual(d, b);
  return b;
}



TEST(UdpLoopback, ADatagramArrivesWhole) {
  UdpReceiver rx("127.0.0.1:0");
  UdpSender tx(loopback_to(rx));
  ASSERT_NE(rx.port(), 0);
  EXPECT_FALSE(rx.poll()) << "nothing sent yet: poll must return at once, empty";
  const std::vector<std::byte> sent = visual(5);
  ASSERT_TRUE(tx.send(sent));
  std::optional<std::span<const std::byte>> got;
  for (int i = 0; i < 2000 && !got; ++i, std::this_thread::sleep_for(1ms)) got = rx.poll();
  ASSERT_TRUE(got);
  EXPECT_TRUE(std::equal(got->begin(), got->end(), sent.begin(), sent.end()));
  EXPECT_EQ(tx.counts().sent, 1u);
  EXPECT_EQ(rx.counts().received, 1u);
}

TEST(UdpLoopback, EveryBadDatagramIsCountedAndNeverApplied) {
  UdpReceiver rx("127.0.0.1:0");
  UdpSender tx(loopback_to(rx));
  VisualStreamFilter f;
  // 1, 2, (3 lost), 5, 4 (reordered), 5 (duplicate), 6, then garbage,
  // a truncated 7, an oversized 7, an FGNetFDM packet on the wrong port,
  // and an empty datagram.
  for (std::uint32_t s : {1u, 2u, 5u, 4u, 5u, 6u}) ASSERT_TRUE(tx.send(visual(s)));
  const std::array<std::byte, 3> garbage{std::byte{0xde}, std::byte{0xad}, std::byte{0xbe}};
  tx.send(garbage);
  const std::vector<std::byte> seven = visual(7);
  tx.send(std::span(seven).first(100));
  std::vector<std::byte> oversized = seven;
  oversized.resize(4000, std::byte{0x55});
  tx.send(oversized);
  std::array<std::byte, kFgNetFdmV24Bytes> fdm{};
  encode_fg_net_fdm(FgNetFdm{}, FgNetFdmVersion::v24, fdm);
  tx.send(fdm);
  tx.send(std::span<const std::byte>{});
  ASSERT_EQ(drain_until(rx, f, 11), 11);

  ASSERT_TRUE(f.has_data());
  EXPECT_EQ(f.newest().sequence, 6u);
  EXPECT_EQ(f.newest().state.north_ft, 600.0);
  const StreamCounts& c = f.counts();
  EXPECT_EQ(c.accepted, 4u);  // 1, 2, 5, 6
  EXPECT_EQ(c.late, 1u);      // 4
  EXPECT_EQ(c.duplicate, 1u);
  EXPECT_EQ(c.malformed, 5u);
  EXPECT_EQ(c.skipped, 2u);   // 3 and 4, jumped over by 5
}

TEST(UdpLoopback, AnyInterfaceAndSenderToAName) {
  UdpReceiver rx(":0");
  UdpSender tx("localhost:" + std::to_string(rx.port()));
  VisualStreamFilter f;
  tx.send(visual(1));
  EXPECT_EQ(drain_until(rx, f, 1), 1);
  EXPECT_EQ(f.counts().accepted, 1u);
}

TEST(UdpLoopback, MulticastGroupReachesTwoListenersOnOnePort) {
  // Two views on one machine listening to one group (the lab's three views
  // as three processes). Needs a multicast route; skip with the reason if
  // the host has none.
  std::optional<UdpReceiver> a, b;
  try {
    a.emplace("239.255.77.1:47311");
    b.emplace("239.255.77.1:47311");
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no multicast on this host: " << e.what();
  }
  UdpSender tx("239.255.77.1:47311");
  if (!tx.send(visual(9))) GTEST_SKIP() << "no multicast route on this host";
  VisualStreamFilter fa, fb;
  EXPECT_EQ(drain_until(*a, fa, 1), 1);
  EXPECT_EQ(drain_until(*b, fb, 1), 1);
  EXPECT_EQ(fa.newest().sequence, 9u);
  EXPECT_EQ(fb.newest().sequence, 9u);
}

TEST(UdpAddress, BadAddressesSayWhatWasExpected) {
  EXPECT_EQ(parse_host_port("10.0.0.2:5500").host, "10.0.0.2");
  EXPECT_EQ(parse_host_port(":3000").port, 3000);
  for (const char* bad : {"5500", "host:", "host:port", "host:70000", "host:-1", "host:55 "}) {
    try {
      parse_host_port(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected HOST:PORT"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(UdpSender(":5500"), std::invalid_argument);
  EXPECT_THROW(UdpSender("no-such-host.invalid:5500"), std::invalid_argument);
  UdpReceiver taken("127.0.0.1:0");
  EXPECT_THROW(UdpReceiver("127.0.0.1:" + std::to_string(taken.port())), std::invalid_argument);
}

}  // namespace
}  // namespace pheagle::net

namespace pheagle::net {
namespace {

// Broadcast on the loopback network (127.255.255.255): the sender switches
// SO_BROADCAST on by itself for a .255 address, or the kernel would refuse.
TEST(UdpLoopback, BroadcastReachesAListenerOnAnyInterface) {
  UdpReceiver rx(":0");
  UdpSender tx("127.255.255.255:" + std::to_string(rx.port()));
  ASSERT_TRUE(tx.send(visual(3))) << "broadcast send refused";
  VisualStreamFilter f;
  EXPECT_EQ(drain_until(rx, f, 1), 1);
}

}  // namespace
}  // namespace pheagle::net
