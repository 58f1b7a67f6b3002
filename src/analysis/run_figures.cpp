#include "analysis/run_figures.h"

#include <algorithm>

#include <fmt/format.h>

#include "sim/units.h"

namespace pheagle::analysis {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), std::string::npos, tail) == 0;
}

// A column as drawn: radians become degrees, and both the axis label and the
// legend name say so.
TimeHistoryPanel panel_of(const std::string& col, const std::vector<double>& t, std::vector<double> v) {
  struct Rule {
    const char* suffix;
    const char* shown_suffix;
    const char* axis_unit;
    double scale;
  };
  static const Rule kRules[] = {{"_radps", "_degps", "deg/s", kDegPerRad}, {"_rad", "_deg", "deg", kDegPerRad},
                                {"_fps", "_fps", "ft/s", 1.0},             {"_ft", "_ft", "ft", 1.0},
                                {"_g", "_g", "g", 1.0}};
  for (const Rule& r : kRules) {
    if (!ends_with(col, r.suffix)) continue;
    const std::string base = col.substr(0, col.size() - std::char_traits<char>::length(r.suffix));
    for (double& x : v) x *= r.scale;
    return {base + " (" + r.axis_unit + ")", {Series{base + r.shown_suffix, t, std::move(v)}}};
  }
  return {col, {Series{col, t, std::move(v)}}};
}

}  // namespace

std::vector<RunFigure> run_figures(const std::string& title, const std::vector<std::string>& columns,
                                   const std::map<std::string, std::vector<double>>& data) {
  std::vector<std::pair<std::string, std::vector<std::string>>> chosen;
  const std::vector<std::string> lon = {"elevator_rad", "throttle", "vt_fps", "alt_ft",
                                        "alpha_rad",    "theta_rad", "q_radps", "nz_g"};
  const std::vector<std::string> lat = {"aileron_rad", "rudder_rad", "beta_rad", "phi_rad",
                                        "p_radps",     "r_radps",    "psi_rad"};
  auto present = [&](const std::vector<std::string>& want) {
    std::vector<std::string> have;
    for (const auto& c : want)
      if (data.count(c)) have.push_back(c);
    return have;
  };
  if (present(lon).size() >= 4) {
    chosen.push_back({"longitudinal", present(lon)});
    chosen.push_back({"lateral", present(lat)});
  } else {
    std::vector<std::string> rest;
    for (const auto& c : columns)
      if (c != "time_s" && data.count(c)) rest.push_back(c);
    for (std::size_t i = 0; i < rest.size(); i += 8) {
      chosen.push_back({fmt::format("signals_{}", i / 8 + 1),
                        std::vector<std::string>(rest.begin() + long(i),
                                                 rest.begin() + long(std::min(rest.size(), i + 8)))});
    }
  }
  std::vector<RunFigure> out;
  const auto t = data.find("time_s");
  if (t == data.end()) return out;
  for (const auto& [name, cols] : chosen) {
    if (cols.empty()) continue;
    RunFigure f;
    f.name = name;
    f.plot.title = title.empty() ? name : title + ": " + name;
    for (const auto& c : cols) f.plot.panels.push_back(panel_of(c, t->second, data.at(c)));
    f.size = PlotSize{1200, int(200 + 170 * cols.size())};
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace pheagle::analysis
