#include "sim/option_quantity.h"

#include <string>

#include "sim/input_error.h"
#include "sim/units.h"

namespace pheagle {

double parse_option_quantity(std::string_view text, std::string_view unit, std::string_view option) {
  const std::string where(option);
  const auto q = parse_quantity(text);
  if (!q) {
    throw InputError(SourcePlace{where, 0, 0}, "value",
                     "a number with an optional unit, e.g. \"1.5 " + std::string(unit) + "\"",
                     "'" + std::string(text) + "'");
  }
  if (q->unit.empty() || q->unit == unit) return q->value;
  const auto v = convert_units(q->value, q->unit, unit);
  if (!v) {
    throw InputError(SourcePlace{where, 0, 0}, "unit",
                     "a unit convertible to " + std::string(unit), "'" + q->unit + "'");
  }
  return *v;
}

}  // namespace pheagle
