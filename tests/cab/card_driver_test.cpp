// Register-level tests of the card drivers against the simulated cards: the
// PCL-812PG protocol (channel select, trigger, polling, byte order, 12-bit
// codes), the D/A words (16 and 12 bit, clamping) and a dead card timing out.
// Expected codes are worked out here from the card's definition
// (offset binary, -5 V = 0, +5 V = full scale).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cab/pcl812_ad_card.h"
#include "cab/register_da_card.h"
#include "cab/sim_cab_cards.h"

namespace pheagle::cab {
namespace {

// Records every access while passing it on to the simulated cards.
class SpyBus final : public PortBus {
 public:
  struct Access { char op; std::uint16_t port; std::uint32_t value; };
  explicit SpyBus(PortBus& inner) : inner_(inner) {}
  std::uint8_t inb(std::uint16_t p) override { auto v = inner_.inb(p); log.push_back({'r', p, v}); return v; }
  void outb(std::uint16_t p, std::uint8_t v) override { log.push_back({'w', p, v}); inner_.outb(p, v); }
  std::uint16_t inw(std::uint16_t p) override { return inner_.inw(p); }
  void outw(std::uint16_t p, std::uint16_t v) override { log.push_back({'W', p, v}); inner_.outw(p, v); }
  std::vector<Access> log;

 private:
  PortBus& inner_;
};

constexpr CardSpan k12{12, -5.0, 5.0};
constexpr CardSpan k16{16, -5.0, 5.0};

TEST(Pcl812AdCard, InitializeSetsGainOneAndSoftwareTrigger) {
  SimCabCards sim;
  Pcl812AdCard ad(sim, 0x220, k12, 100);
  ad.initialize();
  EXPECT_EQ(sim.ad_gain(), 0x00);
  EXPECT_EQ(sim.ad_mode(), 0x01);
}

TEST(Pcl812AdCard, SelectsTriggersPollsThenReadsHighBeforeLow) {
  SimCardLayout layout;
  layout.conversion_polls = 3;
  SimCabCards sim(layout);
  SpyBus spy(sim);
  Pcl812AdCard ad(spy, 0x220, k12, 100);
  sim.set_ad_input(9, 2.5);
  const AdSample s = ad.read(9);
  ASSERT_EQ(spy.log.size(), 2u + 4u + 1u);  // mux, trigger, 3 busy + 1 ready poll, low byte
  EXPECT_EQ(spy.log[0].op, 'w');
  EXPECT_EQ(spy.log[0].port, 0x22a);
  EXPECT_EQ(spy.log[0].value, 9u);
  EXPECT_EQ(spy.log[1].port, 0x22c);
  for (int i = 2; i < 5; ++i) {
    EXPECT_EQ(spy.log[static_cast<std::size_t>(i)].port, 0x225);
    EXPECT_EQ(spy.log[static_cast<std::size_t>(i)].value & 0x10, 0x10u) << "busy poll " << i;
  }
  EXPECT_EQ(spy.log[5].port, 0x225);
  EXPECT_EQ(spy.log[5].value & 0x10, 0u);
  EXPECT_EQ(spy.log[6].port, 0x224);
  // 2.5 V of -5..+5 V is 7.5/10 of 4095 counts = 3071.25 -> 3071 = 0xbff.
  EXPECT_EQ(s.counts, 3071u);
  EXPECT_EQ(spy.log[5].value, 0x0bu);
  EXPECT_EQ(spy.log[6].value, 0xffu);
  EXPECT_TRUE(s.fresh);
  EXPECT_NEAR(s.volts_V, -5.0 + 10.0 * 3071.0 / 4095.0, 1e-12);
  EXPECT_EQ(ad.fault_count(), 0u);
}

TEST(Pcl812AdCard, TwelveBitCodesAtTheEndsAndClampedBeyond) {
  SimCabCards sim;
  Pcl812AdCard ad(sim, 0x220, k12, 100);
  const struct { double in_V; std::uint32_t counts; } cases[] = {
      {-5.0, 0}, {5.0, 4095}, {0.0, 2048}, {-7.0, 0}, {9.0, 4095}, {-2.5, 1024}};
  for (const auto& c : cases) {
    sim.set_ad_input(3, c.in_V);
    EXPECT_EQ(ad.read(3).counts, c.counts) << c.in_V << " V";
  }
  // One count is 10 V / 4095: the resolution the thesis's sticks had.
  sim.set_ad_input(3, 0.0);
  sim.set_ad_input(4, 10.0 / 4095.0);
  EXPECT_EQ(ad.read(4).counts - ad.read(3).counts, 1u);
}

TEST(Pcl812AdCard, EachChannelReadsItsOwnInput) {
  SimCabCards sim;
  Pcl812AdCard ad(sim, 0x220, k12, 100);
  for (int ch = 0; ch < 16; ++ch) sim.set_ad_input(ch, -4.5 + 0.6 * ch);
  for (int ch = 0; ch < 16; ++ch) EXPECT_NEAR(ad.read(ch).volts_V, -4.5 + 0.6 * ch, 10.0 / 4095.0) << ch;
  EXPECT_EQ(sim.conversions(), 16u);
}

TEST(Pcl812AdCard, DeadCardTimesOutAfterMaxPollsHoldsAndCounts) {
  SimCabCards sim;
  SpyBus spy(sim);
  Pcl812AdCard ad(spy, 0x220, k12, 50);
  sim.set_ad_input(2, 1.0);
  const AdSample good = ad.read(2);
  ASSERT_TRUE(good.fresh);
  sim.set_ad_dead(true);
  sim.set_ad_input(2, -3.0);
  spy.log.clear();
  const AdSample held = ad.read(2);
  EXPECT_FALSE(held.fresh);
  EXPECT_EQ(held.counts, good.counts);
  EXPECT_DOUBLE_EQ(held.volts_V, good.volts_V);
  EXPECT_EQ(ad.fault_count(), 1u);
  std::size_t polls = 0;
  for (const auto& a : spy.log) polls += a.op == 'r' && a.port == 0x225;
  EXPECT_EQ(polls, 50u);
  ad.read(2);
  EXPECT_EQ(ad.fault_count(), 2u);
  sim.set_ad_dead(false);
  EXPECT_TRUE(ad.read(2).fresh);
  EXPECT_NEAR(ad.read(2).volts_V, -3.0, 10.0 / 4095.0);
}

TEST(RegisterDaCard, SixteenBitWordsAtBasePlusTwiceTheChannel) {
  SimCabCards sim;
  SpyBus spy(sim);
  RegisterDaCard da(spy, 0x340, k16, 16);
  EXPECT_EQ(da.write(10, 5.0), 65535u);
  EXPECT_EQ(spy.log.back().port, 0x340 + 20);
  EXPECT_EQ(da.write(1, -5.0), 0u);
  EXPECT_EQ(spy.log.back().port, 0x342);
  // 0 V: 32767.5 counts, the nearest code is 32768.
  EXPECT_EQ(da.write(15, 0.0), 32768u);
  EXPECT_EQ(spy.log.back().port, 0x35e);
  EXPECT_EQ(sim.da_code(0, 10), 65535);
  EXPECT_DOUBLE_EQ(sim.da_output(0, 10), 5.0);
  EXPECT_DOUBLE_EQ(sim.da_output(0, 1), -5.0);
  EXPECT_NEAR(sim.da_output(0, 15), 0.0, 10.0 / 65535.0);
}

TEST(RegisterDaCard, TwelveBitCardAndClamping) {
  SimCabCards sim;
  RegisterDaCard da(sim, 0x300, k12, 16);
  EXPECT_EQ(da.write(13, 5.0), 4095u);
  EXPECT_EQ(da.write(12, 12.0), 4095u);
  EXPECT_EQ(da.write(11, -80.0), 0u);
  EXPECT_EQ(da.write(0, 2.5), 3071u);  // 3071.25
  EXPECT_EQ(da.write(1, std::nan("")), 2048u);  // a NaN writes 0 V, not garbage
  EXPECT_DOUBLE_EQ(sim.da_output(1, 13), 5.0);
  EXPECT_DOUBLE_EQ(sim.da_output(1, 11), -5.0);
  EXPECT_NEAR(sim.da_output(1, 0), 2.5, 10.0 / 4095.0);
  // The 16-bit card is untouched by the 12-bit card's words.
  EXPECT_EQ(sim.da_code(0, 0), 32768);
}

TEST(SimCabCards, UnmappedPortsFloatAndDeadDaCardIgnoresWrites) {
  SimCabCards sim;
  EXPECT_EQ(sim.inb(0x280), 0xff);
  sim.set_da_dead(0, true);
  RegisterDaCard da(sim, 0x340, k16, 16);
  da.write(4, 5.0);
  EXPECT_EQ(sim.da_code(0, 4), 32768);
  EXPECT_EQ(sim.unmapped_accesses(), 2u);
}

}  // namespace
}  // namespace pheagle::cab
