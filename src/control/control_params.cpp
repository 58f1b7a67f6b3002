#include "control/control_params.h"

#include <string>

#include "sim/units.h"

namespace pheagle {

int read_size(const Config& params, int fallback) {
  const int size = params.integer("size", fallback);
  if (size < 1) params.fail("size", "a signal width of at least 1", params.describe("size"));
  return size;
}

namespace {
// convert_units(x, u, u) succeeds for any text, so test against the base unit
// of each dimension sim/units.h knows.
bool known_unit(const std::string& unit) {
  for (const char* base : {"rad", "ft", "s", "ft/s", "rad/s", "lbf", "slug", "psf", "K", "1", "g"})
    if (convert_units(1.0, unit, base)) return true;
  return false;
}
}  // namespace

std::vector<double> read_numbers(const Config& params, std::string_view key,
                                 const std::string& unit) {
  if (params.is_string(key)) return {params.number(key, unit)};
  return params.numbers(key, unit);
}

std::string read_unit(const Config& params, std::string_view key) {
  std::string unit = params.string(key, "");
  if (!unit.empty() && !known_unit(unit))
    params.fail(key, "a unit known to PhEagle (rad deg ft m s ms kt ft/s rad/s deg/s lbf N ...)",
                params.describe(key));
  return unit;
}

std::string read_unit_or_implied(const Config& params, std::initializer_list<std::string_view> values) {
  if (params.has("unit")) return read_unit(params);
  static constexpr const char* kInternal[] = {"rad", "rad/s", "ft", "ft/s", "s", "lbf", "slug", "psf", "K", "g"};
  for (std::string_view key : values) {
    if (!params.has(key) || !params.is_string(key)) continue;
    const auto q = parse_quantity(params.string(key));
    if (!q || q->unit.empty() || q->unit == "1") continue;
    for (const char* u : kInternal)
      if (convert_units(1.0, q->unit, u)) return u;
  }
  return "";
}

std::string rate_unit_of(const std::string& unit) {
  if (unit.empty()) return "";
  std::string rate = unit;
  rate.append("/s");
  return known_unit(rate) ? rate : std::string();
}

std::vector<double> read_broadcast(const Config& params, std::string_view key, int size,
                                   double fallback, const std::string& unit) {
  const auto n = static_cast<size_t>(size);
  if (!params.has(key)) return std::vector<double>(n, fallback);
  std::vector<double> v = read_numbers(params, key, unit);
  if (v.size() == 1) return std::vector<double>(n, v[0]);
  if (v.size() != n)
    params.fail(key, "one number or " + std::to_string(size) + " numbers (one per element)",
                params.describe(key));
  return v;
}

double read_positive(const Config& params, std::string_view key, double fallback,
                     const std::string& unit) {
  const double v = params.number(key, fallback, unit);
  if (!(v > 0)) params.fail(key, "a positive number", params.describe(key));
  return v;
}

double read_positive(const Config& params, std::string_view key, const std::string& unit) {
  const double v = params.number(key, unit);
  if (!(v > 0)) params.fail(key, "a positive number", params.describe(key));
  return v;
}

namespace {
double check_time_constant(const Config& params, std::string_view key, double tau, double dt_s) {
  if (!(tau > 0)) params.fail(key, "a positive number", params.describe(key));
  if (tau < time_constant_floor(dt_s))
    params.fail(key,
                "at least half the base step (" + std::to_string(time_constant_floor(dt_s)) +
                    " s); a faster pole makes the fixed-step solver diverge",
                params.describe(key));
  return tau;
}
}  // namespace

double read_time_constant(const Config& params, std::string_view key, double dt_s) {
  return check_time_constant(params, key, params.number(key, "s"), dt_s);
}

double read_time_constant(const Config& params, std::string_view key, double fallback,
                          double dt_s) {
  return check_time_constant(params, key, params.number(key, fallback, "s"), dt_s);
}

}  // namespace pheagle

namespace pheagle {

std::string indexed_name(std::string_view prefix, int index, std::string_view suffix) {
  std::string s(prefix);
  s.append(std::to_string(index));
  s.append(suffix);
  return s;
}

std::string element_name(std::string_view base, int index, int size) {
  std::string s(base);
  if (size == 1) return s;
  s.append("[");
  s.append(std::to_string(index));
  s.append("]");
  return s;
}

}  // namespace pheagle
