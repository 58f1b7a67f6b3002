#include "sim/signal_name.h"

#include <charconv>

namespace pheagle {

std::optional<ParsedSignal> parse_signal(std::string_view s) {
  ParsedSignal out;
  auto dot = s.find('.');
  if (dot == std::string_view::npos || dot == 0) return std::nullopt;
  out.block = std::string(s.substr(0, dot));
  std::string_view rest = s.substr(dot + 1);
  auto br = rest.find('[');
  out.port = std::string(rest.substr(0, br));
  if (out.port.empty()) return std::nullopt;
  if (br == std::string_view::npos) return out;
  if (rest.back() != ']') return std::nullopt;
  std::string_view idx = rest.substr(br + 1, rest.size() - br - 2);
  auto colon = idx.find(':');
  auto to_int = [](std::string_view t, int* v) {
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), *v);
    return ec == std::errc() && p == t.data() + t.size() && *v >= 0;
  };
  int a = 0, b = 0;
  if (colon == std::string_view::npos) {
    if (!to_int(idx, &a)) return std::nullopt;
    out.first = a;
    out.count = 1;
  } else {
    if (!to_int(idx.substr(0, colon), &a) || !to_int(idx.substr(colon + 1), &b) || b <= a)
      return std::nullopt;
    out.first = a;
    out.count = b - a;
  }
  return out;
}

std::string apply_aliases(const std::vector<std::pair<std::string, std::string>>& aliases,
                          std::string_view signal) {
  std::string s(signal);
  for (int round = 0; round < 16; ++round) {
    const auto br = s.find('[');
    const std::string base = s.substr(0, br);
    const std::string rest = br == std::string::npos ? "" : s.substr(br);
    bool changed = false;
    for (const auto& [name, target] : aliases)
      if (name == base) {
        s = target + rest;
        changed = true;
        break;
      }
    if (!changed) break;
  }
  return s;
}

std::string port_description(int size, const std::string& unit) {
  std::string s = "size " + std::to_string(size);
  s += unit.empty() ? ", any unit" : ", unit " + unit;
  return s;
}

}  // namespace pheagle
