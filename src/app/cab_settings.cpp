#include "app/cab_settings.h"

#include <algorithm>
#include <charconv>

#include "cab/cab_cards.h"

namespace pheagle {

namespace {

bool looks_like_host_port(const std::string& s) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= s.size()) return false;
  int port = 0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data() + colon + 1, end, port);
  return ec == std::errc{} && p == end && port >= 1 && port <= 65535;
}

}  // namespace

CabSettings read_cab_settings(const Config& cab, const std::filesystem::path& dir, const std::string& origin) {
  CabSettings s;
  s.place = cab.keys().empty() ? SourcePlace{origin, 0, 0} : cab.place();
  s.backend = cab.choice("backend", cab::cab_backends(), "sim");
  s.node = cab.string("node", "");
  if (!s.node.empty() && !looks_like_host_port(s.node))
    cab.fail("node", "an I/O node address \"host:port\" (port 1-65535)", cab.describe("node"));
  const double timeout_ms = cab.number("timeout_ms", 50.0);
  if (!(timeout_ms >= 1 && timeout_ms <= 1000)) cab.fail("timeout_ms", "a timeout from 1 to 1000 ms", cab.describe("timeout_ms"));
  s.timeout_s = timeout_ms * 1e-3;
  if (cab.has("replay_csv")) {
    const std::filesystem::path p = cab.string("replay_csv");
    s.replay_csv = p.is_absolute() ? p : dir / p;
    if (!s.node.empty() || s.backend != "sim")
      cab.fail("replay_csv", "an A/D replay with the sim backend and no node (it drives the simulated cards)",
               "backend \"" + s.backend + "\"" + (s.node.empty() ? "" : ", node \"" + s.node + "\""));
    if (!std::filesystem::is_regular_file(s.replay_csv))
      cab.fail("replay_csv", "a CSV file of channel volts (time_s, ad0_V .. ad15_V)", "\"" + s.replay_csv.string() + "\": no such file");
  }
  cab.check_all_used();
  return s;
}

}  // namespace pheagle
