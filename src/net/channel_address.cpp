#include "net/channel_address.h"

#include <stdexcept>

#include "net/udp.h"

namespace pheagle::net {

std::string channel_address(const Config& p, const char* key, bool sender) {
  const std::string text = sender ? p.string(key) : p.string(key, "");
  if (!sender && text.empty()) return text;
  try {
    const HostPort hp = parse_host_port(text);
    if (sender && (hp.host.empty() || hp.host == "0.0.0.0" || hp.port == 0))
      p.fail(key, "a destination HOST:PORT with a host and a port > 0 (e.g. 127.0.0.1:5700, 239.1.2.3:3000)",
             "\"" + text + "\"");
  } catch (const std::invalid_argument& e) {
    p.fail(key, "HOST:PORT", e.what());
  }
  return text;
}

}  // namespace pheagle::net
