#include "fdm/stall_aero.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/units.h"

namespace pheagle {

namespace {

double table_value(const StallAero& t, const std::array<double, kMaxStallPoints>& y, double alpha) {
  const int last = t.points - 1;
  if (alpha >= t.alpha_rad[static_cast<std::size_t>(last)]) return y[static_cast<std::size_t>(last)];
  int i = 1;
  while (alpha > t.alpha_rad[static_cast<std::size_t>(i)]) ++i;
  const auto lo = static_cast<std::size_t>(i - 1), hi = static_cast<std::size_t>(i);
  const double f = (alpha - t.alpha_rad[lo]) / (t.alpha_rad[hi] - t.alpha_rad[lo]);
  return y[lo] + f * (y[hi] - y[lo]);
}

double smoothstep(double s) {
  if (s <= 0) return 0;
  if (s >= 1) return 1;
  return s * s * (3 - 2 * s);
}

std::vector<double> column(const Config& cfg, const char* key, std::size_t n) {
  std::vector<double> v = cfg.numbers(key);
  if (v.size() != n)
    cfg.fail(key, fmt::format("{} numbers (one per alpha_deg entry)", n),
             fmt::format("{} numbers", v.size()));
  return v;
}

}  // namespace

StallIncrements stall_increments(const StallAero& t, double alpha) {
  StallIncrements d;
  if (!t.enabled || alpha <= t.alpha_rad[0]) return d;
  d.cl = table_value(t, t.cl, alpha) - (t.cl1 + t.cla_per_rad * alpha);
  d.cd = table_value(t, t.cd, alpha) - (t.cd1 + t.cda_per_rad * alpha);
  d.cm = table_value(t, t.cm, alpha) - (t.cm1 + t.cma_per_rad * alpha);
  d.roll = t.roll_off_cl * smoothstep((alpha - t.stall_alpha_rad) / t.roll_off_ramp_rad);
  return d;
}

StallAero parse_stall_aero(const Config& cfg, const SadData& sad) {
  StallAero t;
  t.cl1 = sad.cl1;
  t.cla_per_rad = sad.cla_per_rad;
  t.cd1 = sad.cd1;
  t.cda_per_rad = sad.cda_per_rad;
  t.cm1 = sad.cm1;
  t.cma_per_rad = sad.cma_per_rad;

  if (cfg.string("source").empty()) cfg.fail("source", "where the numbers come from", "\"\"");
  cfg.string("note", "");
  const double joint = cfg.number("linear_to_alpha_deg", "deg") * kRadPerDeg;
  const std::vector<double> alpha_deg = cfg.numbers("alpha_deg", "deg");
  const std::size_t n = alpha_deg.size();
  if (n < 2 || n + 1 > kMaxStallPoints)
    cfg.fail("alpha_deg", fmt::format("2 to {} breakpoints", kMaxStallPoints - 1),
             fmt::format("{}", n));
  for (std::size_t i = 0; i < n; ++i) {
    const double prev = i == 0 ? joint * kDegPerRad : alpha_deg[i - 1];
    if (!(alpha_deg[i] > prev))
      cfg.fail("alpha_deg",
               fmt::format("increasing angles above linear_to_alpha_deg ({:g})", joint * kDegPerRad),
               fmt::format("{:g} after {:g} (entry {})", alpha_deg[i], prev, i + 1));
  }
  const std::vector<double> cl = column(cfg, "cl", n), cd = column(cfg, "cd", n),
                            cm = column(cfg, "cm", n);
  t.points = static_cast<int>(n) + 1;
  t.alpha_rad[0] = joint;
  t.cl[0] = sad.cl1 + sad.cla_per_rad * joint;
  t.cd[0] = sad.cd1 + sad.cda_per_rad * joint;
  t.cm[0] = sad.cm1 + sad.cma_per_rad * joint;
  for (std::size_t i = 0; i < n; ++i) {
    t.alpha_rad[i + 1] = alpha_deg[i] * kRadPerDeg;
    t.cl[i + 1] = cl[i];
    t.cd[i + 1] = cd[i];
    t.cm[i + 1] = cm[i];
  }

  t.stall_alpha_rad = cfg.number("stall_alpha_deg", "deg") * kRadPerDeg;
  t.enabled = true;
  if (t.stall_alpha_rad <= joint || t.stall_alpha_rad >= t.alpha_rad[n])
    cfg.fail("stall_alpha_deg", "an angle inside the table (above linear_to_alpha_deg)",
             fmt::format("{:g} deg", t.stall_alpha_rad * kDegPerRad));
  const double cl_stall = table_value(t, t.cl, t.stall_alpha_rad);
  for (int i = 0; i < t.points; ++i) {
    if (t.cl[static_cast<std::size_t>(i)] > cl_stall + 1e-12)
      cfg.fail("stall_alpha_deg", "the angle of the table's largest CL (CLmax)",
               fmt::format("{:g} deg, where CL = {:g}, but CL = {:g} at {:g} deg",
                           t.stall_alpha_rad * kDegPerRad, cl_stall,
                           t.cl[static_cast<std::size_t>(i)],
                           t.alpha_rad[static_cast<std::size_t>(i)] * kDegPerRad));
  }
  t.roll_off_cl = cfg.number("roll_off_cl");
  t.roll_off_ramp_rad = cfg.number("roll_off_ramp_deg", "deg") * kRadPerDeg;
  if (!(t.roll_off_ramp_rad > 0))
    cfg.fail("roll_off_ramp_deg", "a positive angle", cfg.describe("roll_off_ramp_deg"));
  cfg.check_all_used();
  return t;
}

StallAero load_stall_file(const std::filesystem::path& path, const SadData& sad) {
  return parse_stall_aero(Config::load_file(path), sad);
}

}  // namespace pheagle
