// The instructor panel's Cab page: its text from a real station cycle on
// the simulated cards (volts and engineering values as the cab file means
// them), and its dials drawn in a real Dear ImGui frame (no window needed:
// the draw lists are built all the same), the needle where the D/A volts
// put it on a 270-degree sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cab/cab_file.h"
#include "cab/sim_cab_cards.h"
#include "ui/cab_page.h"
#include "ui/gauge_dial.h"

#ifdef PHEAGLE_HAVE_IMGUI
#include <imgui.h>
#endif

namespace pheagle {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GaugeDial, TheNeedleSweeps270DegreesFromLowerLeftToLowerRight) {
  EXPECT_DOUBLE_EQ(dial_needle_angle_rad(-5, -5, 5), 0.75 * kPi);   // lower left (y down)
  EXPECT_DOUBLE_EQ(dial_needle_angle_rad(0, -5, 5), 1.5 * kPi);     // straight up
  EXPECT_DOUBLE_EQ(dial_needle_angle_rad(5, -5, 5), 2.25 * kPi);    // lower right
  EXPECT_DOUBLE_EQ(dial_needle_angle_rad(9, -5, 5), 2.25 * kPi);    // clamped
  EXPECT_DOUBLE_EQ(dial_needle_angle_rad(NAN, -5, 5), 1.5 * kPi);   // a NaN writes 0 V: mid-scale
}

TEST(CabPage, TheLinesShowTheLastCycleInVoltsAndValues) {
  auto def = std::make_shared<const cab::CabDefinition>(cab::load_cab_file(cab::default_cab_file()));
  cab::CabStation station(def, cab::CabStationOptions{});
  // 2.5 V is code round(7.5 x 4095/10) = 3071 = 2.4994 V on the 12-bit card: pitch 0.4999 of -1..1.
  station.sim_cards()->set_ad_input(def->ad_channels[static_cast<std::size_t>(def->ad_index("pitch_command_nd"))].channel, 2.5);
  station.cycle(0.0);
  const std::vector<std::string> lines = cab_page_lines(*def, station.state());
  ASSERT_EQ(lines.size(), 3 + def->ad_channels.size());
  EXPECT_NE(lines[0].find("cards in this process"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[0].find("FAULT"), std::string::npos);
  EXPECT_NE(lines[1].find("cab cycle"), std::string::npos);
  EXPECT_NE(lines[2].find("A/D faults 0"), std::string::npos);
  bool found = false;
  for (const auto& l : lines)
    if (l.find("pitch_command_nd") != std::string::npos) {
      found = true;
      EXPECT_NE(l.find("+2.499 V"), std::string::npos) << l;
      EXPECT_NE(l.find("+0.500"), std::string::npos) << l;
    }
  EXPECT_TRUE(found);
  station.sim_cards()->set_ad_dead(true);
  station.cycle(0.01);
  EXPECT_NE(cab_page_lines(*def, station.state())[0].find("FAULT"), std::string::npos);
}

#ifdef PHEAGLE_HAVE_IMGUI
TEST(CabPage, EveryDaChannelIsADialWithItsNeedleAtItsVolts) {
  auto def = std::make_shared<const cab::CabDefinition>(cab::load_cab_file(cab::default_cab_file()));
  cab::CabStation station(def, cab::CabStationOptions{});
  cab::DaValues values = cab::rest_values(*def);
  values[static_cast<std::size_t>(def->da_index("airspeed"))] = 350;  // mid-range of 0 .. 700 kt: 0 V
  station.stage_gauges(values);
  station.cycle(0.0);

  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1024, 2000);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(1000, 1990));
  ImGui::Begin("cab");
  const int dials = draw_cab_page(*def, station.state());
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const double v = station.state().da_V[static_cast<std::size_t>(def->da_index("airspeed"))];
  const DialPoint up = gauge_dial("airspeed", 350, v, -5, 5, 34);
  const ImVec2 q = ImGui::GetCursorScreenPos();
  const DialPoint low = gauge_dial("low end", 0, -5, -5, 5, 34);
  const int vertices = ImGui::GetWindowDrawList()->VtxBuffer.Size;
  ImGui::End();
  ImGui::Render();
  ImGui::DestroyContext();

  EXPECT_EQ(dials, static_cast<int>(def->da_channels.size()));
  EXPECT_EQ(dials, 29);  // 26 gauges + 3 forces, the thesis's count
  EXPECT_GT(vertices, 29 * 32);  // at least a circle's outline per dial
  // 0 V: straight up, 0.85 r above the centre (p + r).
  EXPECT_NEAR(v, 0.0, 10.0 / 65535);
  EXPECT_NEAR(up.x, p.x + 34, 0.01);
  EXPECT_NEAR(up.y, p.y + 34 - 0.85 * 34, 0.01);
  // -5 V: lower left, 135 deg.
  EXPECT_NEAR(low.x, q.x + 34 - 0.85 * 34 * std::sqrt(0.5), 0.01);
  EXPECT_NEAR(low.y, q.y + 34 + 0.85 * 34 * std::sqrt(0.5), 0.01);
}
#endif

}  // namespace
}  // namespace pheagle
