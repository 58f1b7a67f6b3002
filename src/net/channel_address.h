#pragma once
// The "send"/"listen" keys of the publishing blocks, checked at load (the
// socket itself opens per run, net/network_channel.h).
#include <string>

#include "sim/config.h"

namespace pheagle::net {

// The address under `key`, checked as HOST:PORT (a sender also needs a
// host); a Config error naming file, line, key and what was found otherwise.
std::string channel_address(const Config& p, const char* key, bool sender);

}  // namespace pheagle::net
