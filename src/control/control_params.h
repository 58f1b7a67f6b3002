#pragma once
// Reading the parameters every generic control block shares: `size` (the
// width of its signals) and `unit` (the unit its ports declare; "" leaves
// them unchecked), plus the vector and rate conventions built on them.
// Errors go through Config::fail, so they name file, line, expectation and
// what was found.
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config.h"

namespace pheagle {

// `size` (default `fallback`): a positive integer.
int read_size(const Config& params, int fallback = 1);

// A unit key (default "unit"): absent or "" means unchecked; otherwise a
// unit that sim/units.h knows.
std::string read_unit(const Config& params, std::string_view key = "unit");
// The same, and when `unit` is not written, the unit the first of `values`
// written with one implies, in PhEagle's internal units: y_min = "-25 deg"
// makes a pid speak rad (sim/units.h: ft, slug, lbf, s, rad and their
// compounds). "" when neither says.
std::string read_unit_or_implied(const Config& params, std::initializer_list<std::string_view> values);

// The unit of a rate of `unit` ("rad" -> "rad/s") when sim/units.h knows it,
// else "" (the rate is then taken as a bare number per second).
std::string rate_unit_of(const std::string& unit);

// An array of numbers, or one number (also "2 deg"), in `unit`.
std::vector<double> read_numbers(const Config& params, std::string_view key,
                                 const std::string& unit);

// A number or an array for `size` elements: a single number is broadcast,
// an array must have exactly `size` entries. Absent: `fallback` broadcast.
std::vector<double> read_broadcast(const Config& params, std::string_view key, int size,
                                   double fallback, const std::string& unit);

// Positive (> 0) number checks with the block's own wording.
double read_positive(const Config& params, std::string_view key, double fallback,
                     const std::string& unit);
double read_positive(const Config& params, std::string_view key, const std::string& unit);

// A filter time constant in s: at least half the base step. A faster pole
// than that is not resolved by a fixed step and makes the explicit solvers
// diverge (Euler needs dt/tau < 2, RK4 < 2.78; AB2 < 1 needs tau > dt).
double read_time_constant(const Config& params, std::string_view key, double dt_s);
double read_time_constant(const Config& params, std::string_view key, double fallback,
                          double dt_s);
// The live floor that matches it, for on_param_changed.
inline double time_constant_floor(double dt_s) { return 0.5 * dt_s; }

}  // namespace pheagle

namespace pheagle {

// Port and state names such as "u2" or "x[1]" ("prefix" + index + "suffix").
// (Built with append: GCC 12 warns falsely, -Wrestrict, on "literal" + std::string.)
std::string indexed_name(std::string_view prefix, int index, std::string_view suffix = "");
// "x" for a scalar signal, "x[i]" for element i of a vector one.
std::string element_name(std::string_view base, int index, int size);

}  // namespace pheagle
