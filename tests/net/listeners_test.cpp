// The FlightGear and DIS listeners on real loopback sockets: garbage, wrong
// versions, other exercises, our own echo, a full table, timeouts; counted,
// never applied.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <thread>
#include <vector>

#include "net/dis_entity_table.h"
#include "net/fg_net_fdm_stream.h"
#include "net/loopback.h"
#include "net/udp.h"

namespace pheagle::net {
namespace {

using namespace std::chrono_literals;
using test::drain_until;
using test::loopback_to;


std::vector<std::byte> fdm(FgNetFdmVersion v, double altitude_m) {
  FgNetFdm f;
  f.altitude_m = altitude_m;
  std::vector<std::byte> b(fg_net_fdm_size(v));
  encode_fg_net_fdm(f, v, b);
  return b;
}

TEST(FgNetFdmListener, OnlyTheConfiguredVersionIsApplied) {
  UdpReceiver rx("127.0.0.1:0");
  UdpSender tx(loopback_to(rx));
  FgNetFdmStreamFilter view(FgNetFdmVersion::v25);
  tx.send(fdm(FgNetFdmVersion::v25, 100));
  tx.send(fdm(FgNetFdmVersion::v24, 999));  // a 2020.3 sender: 408 bytes
  std::vector<std::byte> lying = fdm(FgNetFdmVersion::v25, 999);
  lying[3] = std::byte{24};  // 552 bytes claiming version 24
  tx.send(lying);
  std::vector<std::byte> overrun = fdm(FgNetFdmVersion::v25, 999);
  overrun[123] = std::byte{200};  // num_engines = 200
  tx.send(overrun);
  const std::array<std::byte, 2> garbage{std::byte{1}, std::byte{2}};
  tx.send(garbage);
  tx.send(fdm(FgNetFdmVersion::v25, 200));
  ASSERT_EQ(drain_until(rx, view, 6, 3.0), 6);
  EXPECT_EQ(view.newest().altitude_m, 200);
  EXPECT_EQ(view.counts().accepted, 2u);
  EXPECT_EQ(view.counts().wrong_size, 2u);
  EXPECT_EQ(view.counts().wrong_version, 1u);
  EXPECT_EQ(view.counts().bad_count, 1u);
  EXPECT_NEAR(view.silence_s(3.5), 0.5, 1e-12);
}

std::vector<std::byte> pdu(std::uint8_t exercise, DisEntityId id, double x_m, std::uint8_t version = 7) {
  EntityStatePdu p;
  p.protocol_version = version;
  p.exercise_id = exercise;
  p.entity_id = id;
  p.location_ecef_m = {x_m, 0, 0};
  p.velocity_ecef_mps = {10, 0, 0};
  p.dr_algorithm = DeadReckoning::fpw;
  std::vector<std::byte> b(kEntityStatePduBytes);
  encode_entity_state(p, b);
  return b;
}

TEST(DisListener, KeepsOtherEntitiesOfOurExerciseOnly) {
  UdpReceiver rx("127.0.0.1:0");
  UdpSender tx(loopback_to(rx));
  const DisEntityId own{1, 1, 1}, wingman{1, 1, 2}, tanker{2, 5, 9};
  DisEntityTable table(3, own);
  tx.send(pdu(3, wingman, 6378137.0));
  tx.send(pdu(3, tanker, 6378200.0, 6));
  tx.send(pdu(3, own, 0.0));       // our own echo
  tx.send(pdu(4, wingman, 0.0));   // another exercise
  std::vector<std::byte> fire = pdu(3, wingman, 0.0);
  fire[2] = std::byte{2};          // a fire PDU
  tx.send(fire);
  std::vector<std::byte> short_pdu = pdu(3, wingman, 0.0);
  short_pdu.resize(100);
  tx.send(short_pdu);
  std::vector<std::byte> bad_version = pdu(3, wingman, 0.0);
  bad_version[0] = std::byte{9};
  tx.send(bad_version);
  tx.send(pdu(3, wingman, 6378150.0));  // the wingman moved
  ASSERT_EQ(drain_until(rx, table, 8, 10.0), 8);

  EXPECT_EQ(table.size(), 2u);
  const DisEntityTable::Entry* w = table.find(wingman);
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->last.location_ecef_m[0], 6378150.0);
  EXPECT_EQ(table.find(own), nullptr);
  const DisEntityCounts& c = table.counts();
  EXPECT_EQ(c.accepted, 3u);
  EXPECT_EQ(c.own, 1u);
  EXPECT_EQ(c.other_exercise, 1u);
  EXPECT_EQ(c.other_pdu_types, 1u);
  EXPECT_EQ(c.malformed, 2u);
  // Dead reckoned 1.5 s after it arrived at 10 m/s (FPW).
  EXPECT_NEAR(dead_reckon(w->model, 11.5).position_ecef_m.x(), 6378165.0, 1e-6);

  table.expire(21.9);
  EXPECT_EQ(table.size(), 2u);
  table.expire(22.1);  // 12 s of silence
  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(table.counts().timed_out, 2u);
}

TEST(DisListener, AFullTableCountsAndKeepsWhatItHas) {
  DisEntityTable table(1, {1, 1, 1});
  for (std::uint16_t i = 0; i < DisEntityTable::kCapacity + 3; ++i)
    table.offer(pdu(1, {2, 2, static_cast<std::uint16_t>(i + 10)}, 1.0), 0.0);
  EXPECT_EQ(table.size(), DisEntityTable::kCapacity);
  EXPECT_EQ(table.counts().table_full, 3u);
  // An entity already in the table still updates.
  table.offer(pdu(1, {2, 2, 10}, 5.0), 1.0);
  EXPECT_EQ(table.find({2, 2, 10})->last.location_ecef_m[0], 5.0);
}

}  // namespace
}  // namespace pheagle::net
