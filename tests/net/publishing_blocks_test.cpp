// The publishing blocks (visual_out, flightgear_out, dis) in a built diagram,
// with their per-run channels bound (net/network_channels.h), sending over
// real loopback sockets to receivers that decode what arrives. The vehicle is
// a test block flying a straight line at known speed, so every received
// field is checked against numbers computed here: the position at the step's
// time, geodetic by the WGS-84 radii of curvature written out in this file,
// ECEF by the textbook formula, the DIS heartbeat from IEEE 1278.1's 5 s.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <unistd.h>

#include "net/dis_block.h"
#include "net/dis_entity_state.h"
#include "net/fg_net_fdm.h"
#include "net/flightgear_out_block.h"
#include "net/network_channels.h"
#include "net/udp.h"
#include "net/visual_out_block.h"
#include "net/visual_stream.h"
#include "sim/diagram.h"
#include "sim/input_error.h"
#include "sim/simulation.h"
#include "support/allocation_counter.h"

namespace pheagle::net {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kSpeed_fps = 200, kAlt_ft = 1500;

// North at 200 ft/s, level, wings level, heading north.
class StraightLine final : public Block {
 public:
  StraightLine() : Block("test_line", "aircraft") {
    north_ = declare_output("north_ft", 1, "ft", false, "");
    alt_ = declare_output("alt_ft", 1, "ft", false, "");
    u_ = declare_output("u_fps", 1, "ft/s", false, "");
    vn_ = declare_output("vnorth_fps", 1, "ft/s", false, "");
    quat_ = declare_output("quat", 4, "1", false, "");
  }
  void calc_state_outputs(const BlockContext& c) const override {
    c.out(north_)[0] = kSpeed_fps * c.t_s();
    c.out(alt_)[0] = kAlt_ft;
    c.out(u_)[0] = kSpeed_fps;
    c.out(vn_)[0] = kSpeed_fps;
    double* q = c.out(quat_);
    q[0] = 1, q[1] = q[2] = q[3] = 0;
  }

 private:
  OutputPort north_, alt_, u_, vn_, quat_;
};

std::unique_ptr<Simulation> flight_with(const BlockType& type, const std::string& params) {
  DiagramBuilder b;
  b.add(std::make_unique<StraightLine>());
  b.add(type.make("out", Config::parse(params, "test.toml"), LoadContext{}));
  for (const char* p : {"north_ft", "alt_ft", "u_fps", "vnorth_fps", "quat"}) b.connect("out", p, std::string("aircraft.") + p);
  auto sim = std::make_unique<Simulation>(std::shared_ptr<const Diagram>(b.build(0.01)), SolverKind::euler);
  sim->initialize();
  return sim;
}

std::string to(const UdpReceiver& rx) { return "\"127.0.0.1:" + std::to_string(rx.port()) + "\""; }

std::vector<std::vector<std::byte>> receive(UdpReceiver& rx, std::size_t expected) {
  std::vector<std::vector<std::byte>> got;
  for (int tries = 0; tries < 200 && got.size() < expected; ++tries) {
    if (auto d = rx.poll()) {
      got.emplace_back(d->begin(), d->end());
      tries = 0;
    } else {
      usleep(1000);  // the sender is in this thread: the datagrams are queued already, this is slack
    }
  }
  return got;
}

// WGS-84, written out here rather than taken from net/geodesy.
constexpr double kA = 6378137.0, kF = 1 / 298.257223563, kE2 = kF * (2 - kF);
double meridian_m(double lat) { return kA * (1 - kE2) / std::pow(1 - kE2 * std::sin(lat) * std::sin(lat), 1.5); }
double prime_m(double lat) { return kA / std::sqrt(1 - kE2 * std::sin(lat) * std::sin(lat)); }

TEST(VisualOutBlock, SendsEveryStepWithSequenceAndTheStateOfThatStep) {
  UdpReceiver rx("127.0.0.1:0");
  auto sim = flight_with(visual_out_block_type(), "send = " + to(rx) + "\nsource_id = 7\n");
  NetworkChannels net(*sim);
  ASSERT_EQ(net.channels().size(), 1u);
  for (int i = 0; i < 50; ++i) sim->step();
  const auto got = receive(rx, 50);
  ASSERT_EQ(got.size(), 50u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    VisualDatagram d;
    ASSERT_EQ(decode_visual(got[i], d), VisualDecode::ok);
    EXPECT_EQ(d.sequence, i);
    EXPECT_EQ(d.source_id, 7);
    EXPECT_NEAR(d.state.time_s, 0.01 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(d.state.north_ft, kSpeed_fps * 0.01 * static_cast<double>(i), 1e-9);
    EXPECT_EQ(d.state.alt_ft, kAlt_ft);
    EXPECT_EQ(d.state.q0, 1.0);
  }
  // The run's count is a discrete state of the block.
  EXPECT_EQ(sim->context().xd[0], 50.0);
  EXPECT_EQ(net.channels()[0]->counts().published, 50u);
}

TEST(VisualOutBlock, AnUnboundRunSendsNothingAndCountsNothing) {
  UdpReceiver rx("127.0.0.1:0");
  auto sim = flight_with(visual_out_block_type(), "send = " + to(rx) + "\n");
  for (int i = 0; i < 5; ++i) sim->step();
  EXPECT_TRUE(receive(rx, 1).empty());
  EXPECT_EQ(sim->context().xd[0], 0.0);
}

TEST(VisualOutBlock, BadAddressesAreRefusedAtLoadNamingTheKey) {
  const BlockType t = visual_out_block_type();
  for (const char* bad : {"send = \"eagle:57OO\"\n", "send = \":5700\"\n", "send = \"127.0.0.1:0\"\n"}) {
    try {
      t.make("v", Config::parse(bad, "s.toml"), LoadContext{});
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("s.toml:1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("send"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(t.make("v", Config::parse("send = \"127.0.0.1:5700\"\nsource_id = 70000\n", "s.toml"), LoadContext{}),
               InputError);
}

TEST(FlightGearOutBlock, SendsFgNetFdmAtItsRateWithGeodeticFromTheRunway) {
  UdpReceiver rx("127.0.0.1:0");
  // Runway 09 at 37.6 N 122.4 W laid along the sim's north: true heading 90.
  auto sim = flight_with(flightgear_out_block_type(),
                         "send = " + to(rx) + "\nversion = 25\nrate_hz = 20\nrunway_lat_deg = 37.6\n"
                         "runway_lon_deg = -122.4\nrunway_elevation_ft = 10\nrunway_true_heading_deg = 90\n");
  NetworkChannels net(*sim);
  for (int i = 0; i < 100; ++i) sim->step();  // t = 0 .. 0.99: 20 Hz -> 20 datagrams
  const auto got = receive(rx, 21);
  ASSERT_EQ(got.size(), 20u);
  FgNetFdm f;
  ASSERT_EQ(decode_fg_net_fdm(got.back(), FgNetFdmVersion::v25, f), FgNetFdmDecode::ok);
  EXPECT_EQ(got.back().size(), 552u);
  // The last is t = 0.95 s: 190 ft along the sim's north = true east.
  const double lat0 = 37.6 * kDeg, h0 = 10 * 0.3048, e_m = 190 * 0.3048;
  EXPECT_NEAR(f.latitude_rad, lat0, 1e-12);
  EXPECT_NEAR(f.longitude_rad, -122.4 * kDeg + e_m / ((prime_m(lat0) + h0) * std::cos(lat0)), 1e-11);
  EXPECT_NEAR(f.altitude_m, h0 + kAlt_ft * 0.3048, 1e-6);
  EXPECT_NEAR(f.psi_rad, 90 * kDeg, 1e-6);
  EXPECT_NEAR(f.v_east_fps, kSpeed_fps, 1e-3);
  (void)meridian_m;
}

TEST(DisBlock, SendsTheFirstPduThenOnTheHeartbeatForAStraightLine) {
  UdpReceiver rx("127.0.0.1:0");
  auto sim = flight_with(dis_block_type(), "send = " + to(rx) + "\nversion = 6\nexercise_id = 3\nsite_id = 11\n"
                                           "application_id = 12\nentity_id = 13\ndead_reckoning = \"fpw\"\n"
                                           "runway_lat_deg = 0\nrunway_lon_deg = 0\nrunway_elevation_ft = 0\n"
                                           "runway_true_heading_deg = 0\n");
  NetworkChannels net(*sim);
  for (int i = 0; i <= 600; ++i) sim->step();  // t = 0 .. 6 s: FPW is exact, so t = 0 and the 5 s heartbeat
  const auto got = receive(rx, 3);
  ASSERT_EQ(got.size(), 2u);
  EntityStatePdu p;
  ASSERT_EQ(decode_entity_state(got[1], p), DisDecode::ok);
  EXPECT_EQ(p.protocol_version, 6);
  EXPECT_EQ(p.exercise_id, 3);
  EXPECT_EQ(p.entity_id, (DisEntityId{11, 12, 13}));
  EXPECT_EQ(p.dr_algorithm, DeadReckoning::fpw);
  // At the equator and the prime meridian, 1000 ft north (t = 5 s) and 1500 ft up:
  // ECEF x = (N + h) cos(lat), z = (N (1 - e^2) + h) sin(lat), lat = n / (M + 0).
  const double lat = 1000 * 0.3048 / meridian_m(0), h = kAlt_ft * 0.3048;
  EXPECT_NEAR(p.location_ecef_m[0], (prime_m(lat) + h) * std::cos(lat), 1e-3);
  EXPECT_NEAR(p.location_ecef_m[1], 0.0, 1e-6);
  EXPECT_NEAR(p.location_ecef_m[2], (prime_m(lat) * (1 - kE2) + h) * std::sin(lat), 1e-3);
  // Northward at the equator: velocity along +z of ECEF.
  EXPECT_NEAR(p.velocity_ecef_mps[2], kSpeed_fps * 0.3048, 1e-3);
}

TEST(PublishingBlocks, TheStepAllocatesNothingWithEveryChannelSending) {
  UdpReceiver rx("127.0.0.1:0");
  for (const BlockType& t : {visual_out_block_type(), flightgear_out_block_type(), dis_block_type()}) {
    auto sim = flight_with(t, "send = " + to(rx) + "\nrate_hz = 100\n");
    NetworkChannels net(*sim);
    sim->step();
    std::size_t n = 0;
    {
      pheagle::testing::AllocationCounter counter;
      for (int i = 0; i < 100; ++i) sim->step();
      n = counter.count();
    }
    EXPECT_EQ(n, 0u) << t.type;
    EXPECT_GE(net.channels()[0]->counts().published, 1u) << t.type;
    while (rx.poll()) {
    }
  }
}

}  // namespace
}  // namespace pheagle::net
