#include "cli/param_defaults.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "sim/config.h"
#include "sim/units.h"

namespace pheagle::cli {

namespace {

std::string values_text(const std::vector<double>& v, const std::string& unit) {
  auto one = [&](double x) {
    std::string s = std::isinf(x) ? (x < 0 ? "-inf" : "inf") : fmt::format("{:g}", x);
    if (unit == "rad" && std::isfinite(x) && x != 0) s += fmt::format(" ({:g} deg)", x * kDegPerRad);
    return s;
  };
  if (v.size() == 1) return one(v[0]);
  if (v.size() > 6) return fmt::format("{} values", v.size());
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + one(v[i]);
  return s + "]";
}

// The example's TOML text without the line that sets `key` (examples are
// one key per line).
std::string without_key(const std::string& example, const std::string& key, bool* found) {
  std::istringstream in(example);
  std::string out, line;
  *found = false;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    std::string k = eq == std::string::npos ? "" : line.substr(0, eq);
    while (!k.empty() && k.back() == ' ') k.pop_back();
    if (k == key) {
      *found = true;
      continue;
    }
    out += line + "\n";
  }
  return out;
}

const ParamInfo* find_param(const Block& b, const std::string& name) {
  for (const auto& p : b.params())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

std::string param_default_text(const BlockType& type, const ParamInfo& param, const LoadContext& load) {
  bool written = false;
  const std::string text = without_key(type.example, param.name, &written);
  if (!written) return "default " + values_text(param.initial, param.unit);  // the example leaves it at its default
  try {
    const auto b = type.make("example", Config::parse(text, "example of " + type.type), load);
    const ParamInfo* p = find_param(*b, param.name);
    if (!p) return "derived";
    return "default " + values_text(p->initial, p->unit);
  } catch (const std::exception&) {
    return "required";
  }
}

}  // namespace pheagle::cli
