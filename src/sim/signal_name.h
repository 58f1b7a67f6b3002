#pragma once
// Signal names as a scenario writes them: "block.port", "block.port[i]",
// "block.port[i:j]" (elements i..j-1), and aliases ("sub.port" ->
// "sub/inner.port") that subsystems publish.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pheagle {

struct ParsedSignal {
  std::string block, port;
  int first = 0, count = -1;  // count -1 = the whole port
};

std::optional<ParsedSignal> parse_signal(std::string_view s);

// "a.b[2]" with a -> target "x/y.z" for "a.b": "x/y.z[2]". Aliases may
// chain (nested subsystems); a cycle is cut after a few rounds.
std::string apply_aliases(const std::vector<std::pair<std::string, std::string>>& aliases,
                          std::string_view signal);

// "size 3, unit ft" / "size 1, any unit", for wiring messages.
std::string port_description(int size, const std::string& unit);

}  // namespace pheagle
