// The atmosphere block: topology, outputs in English units against the 1976
// table, non-standard days, density matching, and a bad-input test per check.
#include "fdm/atmosphere_block.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/all_blocks.h"
#include "sim/config.h"
#include "sim/diagram.h"
#include "sim/input_error.h"

namespace pheagle {
namespace {

// A constant source for the test diagrams (state output: no feedthrough).
class Constant final : public Block {
 public:
  Constant(std::string name, double value, std::string unit)
      : Block("test_constant", std::move(name)), value_(value) {
    y_ = declare_output("y", 1, std::move(unit), false, "the value");
  }
  void calc_state_outputs(const BlockContext& c) const override { c.out(y_)[0] = value_; }

 private:
  double value_;
  OutputPort y_;
};

std::unique_ptr<Block> make(const std::string& toml) {
  const BlockType* t = all_blocks().find("atmosphere");
  EXPECT_NE(t, nullptr);
  const Config cfg = Config::parse(toml, "atm.toml");
  auto b = t->make("atm", cfg, LoadContext{});
  cfg.check_all_used();
  return b;
}

struct Probe {
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Context> context;
  double at(const std::string& port) const {
    return context->signals[static_cast<size_t>(diagram->find_signal("atm." + port).offset)];
  }
};

Probe evaluate(const std::string& toml, double alt_ft) {
  DiagramBuilder b;
  b.add(make(toml));
  b.add(std::make_unique<Constant>("alt", alt_ft, "ft"));
  b.connect("atm", "alt_ft", "alt.y");
  Probe p{b.build(0.01), nullptr};
  p.context = p.diagram->make_context();
  p.diagram->initialize(*p.context);
  p.diagram->evaluate_outputs(*p.context, 0, p.context->x.data(), true);
  return p;
}

TEST(AtmosphereBlock, RegistryEntryBuildsFromItsExampleAndDocumentsItself) {
  const BlockType* t = all_blocks().find("atmosphere");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->category, "flight model");
  EXPECT_FALSE(t->summary.empty());
  EXPECT_FALSE(t->equations.empty());
  const Config cfg = Config::parse(t->example, "atmosphere example");
  std::unique_ptr<Block> b;
  ASSERT_NO_THROW(b = t->make("b", cfg, LoadContext{}));
  EXPECT_NO_THROW(cfg.check_all_used());
  for (const auto& p : b->inputs()) EXPECT_FALSE(p.doc.empty()) << p.name;
  for (const auto& p : b->outputs()) EXPECT_FALSE(p.doc.empty()) << p.name;
  for (const auto& p : b->params()) EXPECT_FALSE(p.doc.empty()) << p.name;
}

TEST(AtmosphereBlock, Topology) {
  const auto b = make("");
  EXPECT_EQ(b->type(), "atmosphere");
  ASSERT_EQ(b->inputs().size(), 1u);
  EXPECT_EQ(b->inputs()[0].name, "alt_ft");
  EXPECT_EQ(b->inputs()[0].unit, "ft");
  EXPECT_TRUE(b->inputs()[0].feedthrough);
  EXPECT_FALSE(b->inputs()[0].optional);
  const char* names[] = {"temperature_K", "pressure_psf", "density_slugft3", "sound_speed_fps"};
  const char* units[] = {"K", "psf", "slug/ft^3", "ft/s"};
  ASSERT_EQ(b->outputs().size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b->outputs()[i].name, names[i]);
    EXPECT_EQ(b->outputs()[i].unit, units[i]);
    EXPECT_EQ(b->outputs()[i].size, 1);
    EXPECT_TRUE(b->outputs()[i].direct);
  }
  EXPECT_EQ(b->num_continuous_states(), 0);
  EXPECT_EQ(b->num_discrete_states(), 0);
}

TEST(AtmosphereBlock, EnglishOutputsMatchTheTable) {
  // 1976 table, 5000 m = 16404.2 ft: 255.676 K, 54048 Pa, 0.73643 kg/m^3, 320.55 m/s;
  // converted by hand: 1 psf = 47.880259 Pa, 1 slug/ft^3 = 515.37882 kg/m^3.
  const Probe p = evaluate("", 5000 / 0.3048);
  EXPECT_NEAR(p.at("temperature_K"), 255.676, 0.001);
  EXPECT_NEAR(p.at("pressure_psf"), 54048 / 47.880259, 1.0 / 47.88);
  EXPECT_NEAR(p.at("density_slugft3"), 0.73643 / 515.37882, 1e-5 / 515.4);
  EXPECT_NEAR(p.at("sound_speed_fps"), 320.55 / 0.3048, 0.01 / 0.3048);
  // Sea level in English units: 2116.22 psf, 0.0023769 slug/ft^3, 1116.45 ft/s.
  const Probe sl = evaluate("", 0);
  EXPECT_NEAR(sl.at("pressure_psf"), 2116.22, 0.01);
  EXPECT_NEAR(sl.at("density_slugft3"), 0.0023769, 1e-7);
  EXPECT_NEAR(sl.at("sound_speed_fps"), 1116.45, 0.01);
}

TEST(AtmosphereBlock, NonStandardDay) {
  // A 30 C day at 1000 hPa: sea level gives the parameters back; density by
  // the ideal gas law with R = 287.0531 J/(kg K).
  const Probe p = evaluate("sea_level_temperature_K = \"303.15 K\"\nsea_level_pressure_Pa = 100000", 0);
  EXPECT_NEAR(p.at("temperature_K"), 303.15, 1e-9);
  EXPECT_NEAR(p.at("pressure_psf"), 100000 / 47.880259, 1e-3);
  EXPECT_NEAR(p.at("density_slugft3"), 100000 / (287.0531 * 303.15) / 515.37882, 1e-9);
  // 15 K warmer everywhere below 86 km.
  const Probe hot = evaluate("sea_level_temperature_K = 303.15", 30000);
  const Probe std_day = evaluate("", 30000);
  EXPECT_NEAR(hot.at("temperature_K") - std_day.at("temperature_K"), 15.0, 1e-9);
}

TEST(AtmosphereBlock, DensityMatchingHitsTheSadDensity) {
  // The thesis's trimmed atmosphere: 0.00237254 slug/ft^3 at 2.153 ft.
  const Probe p = evaluate("match_density_slugft3 = 0.00237254\nmatch_alt_ft = 2.153", 2.153);
  EXPECT_NEAR(p.at("density_slugft3"), 0.00237254, 1e-15);
  const Probe std_day = evaluate("", 2.153);
  EXPECT_EQ(p.at("temperature_K"), std_day.at("temperature_K"));  // temperatures kept
  // Pressure scaled by the density ratio, at every altitude.
  const Probe high = evaluate("match_density_slugft3 = 0.00237254\nmatch_alt_ft = 2.153", 20000);
  const Probe high_std = evaluate("", 20000);
  EXPECT_NEAR(high.at("pressure_psf") / high_std.at("pressure_psf"),
              0.00237254 / std_day.at("density_slugft3"), 1e-12);
}

void expect_bad(const std::string& toml, const std::string& key, const std::string& expected,
                const std::string& found, int line) {
  try {
    make(toml);
    ADD_FAILURE() << "accepted: " << toml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("atm.toml:" + std::to_string(line)), std::string::npos) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected " + expected), std::string::npos) << msg;
    EXPECT_NE(msg.find(found), std::string::npos) << msg;
  }
}

TEST(AtmosphereBlockBadInput, TemperatureTooLow) {
  expect_bad("sea_level_temperature_K = 90", "sea_level_temperature_K",
             "a sea-level temperature above 101.204 K", "90", 1);
}

TEST(AtmosphereBlockBadInput, TemperatureTooHigh) {
  expect_bad("\nsea_level_temperature_K = 450", "sea_level_temperature_K", "a sea-level temperature",
             "450", 2);
}

TEST(AtmosphereBlockBadInput, NegativePressure) {
  expect_bad("sea_level_pressure_Pa = -5", "sea_level_pressure_Pa", "a positive pressure", "-5", 1);
}

TEST(AtmosphereBlockBadInput, PressureAndDensityMatchTogether) {
  expect_bad("match_density_slugft3 = 0.002\nsea_level_pressure_Pa = 101325", "sea_level_pressure_Pa",
             "either sea_level_pressure_Pa or match_density_slugft3", "both", 2);
}

TEST(AtmosphereBlockBadInput, MatchAltitudeWithoutDensity) {
  expect_bad("match_alt_ft = 100", "match_alt_ft", "match_density_slugft3 beside it", "alone", 1);
}

TEST(AtmosphereBlockBadInput, NonPositiveMatchDensity) {
  expect_bad("match_density_slugft3 = 0", "match_density_slugft3", "a positive density", "0", 1);
}

TEST(AtmosphereBlockBadInput, MatchAltitudeOutOfRange) {
  expect_bad("match_density_slugft3 = 0.002\nmatch_alt_ft = \"300000 ft\"", "match_alt_ft",
             "an altitude from -16404 ft to 282152 ft", "300000 ft", 2);
}

}  // namespace
}  // namespace pheagle
