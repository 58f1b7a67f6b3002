#include "ui/gauge_dial.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#ifdef PHEAGLE_HAVE_IMGUI
#include <imgui.h>

#include <fmt/format.h>
#endif

namespace pheagle {

double dial_needle_angle_rad(double volts, double v_min, double v_max) {
  constexpr double kStart = 0.75 * std::numbers::pi, kSweep = 1.5 * std::numbers::pi;  // 135 deg, 270 deg
  const double f = v_max != v_min && std::isfinite(volts) ? std::clamp((volts - v_min) / (v_max - v_min), 0.0, 1.0) : 0.5;
  return kStart + kSweep * f;
}

#ifdef PHEAGLE_HAVE_IMGUI
DialPoint gauge_dial(std::string_view label, double value, double volts, double v_min, double v_max, float radius) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const ImVec2 c(p.x + radius, p.y + radius);
  dl->AddCircleFilled(c, radius, IM_COL32(20, 20, 24, 255), 32);
  dl->AddCircle(c, radius, IM_COL32(200, 200, 200, 255), 32, 1.5f);
  for (int i = 0; i <= 10; ++i) {  // a tick every tenth of the range
    const double a = dial_needle_angle_rad(v_min + (v_max - v_min) * i / 10.0, v_min, v_max);
    const float ca = static_cast<float>(std::cos(a)), sa = static_cast<float>(std::sin(a));
    const float r0 = radius * (i % 5 == 0 ? 0.78f : 0.86f);
    dl->AddLine(ImVec2(c.x + r0 * ca, c.y + r0 * sa), ImVec2(c.x + 0.95f * radius * ca, c.y + 0.95f * radius * sa),
                IM_COL32(200, 200, 200, 255), 1.0f);
  }
  const double a = dial_needle_angle_rad(volts, v_min, v_max);
  const DialPoint tip{c.x + 0.85f * radius * static_cast<float>(std::cos(a)),
                      c.y + 0.85f * radius * static_cast<float>(std::sin(a))};
  dl->AddLine(c, ImVec2(tip.x, tip.y), IM_COL32(255, 190, 40, 255), 2.0f);
  dl->AddCircleFilled(c, 0.08f * radius, IM_COL32(255, 190, 40, 255), 12);
  ImGui::Dummy(ImVec2(2 * radius, 2 * radius));
  const std::string name(label);
  ImGui::TextUnformatted(name.c_str());
  ImGui::Text("%.4g  %+.3f V", value, volts);
  return tip;
}
#else
DialPoint gauge_dial(std::string_view, double, double, double, double, float) { return {}; }
#endif

}  // namespace pheagle
