#include "net/network_channels.h"

#include <exception>

#include <spdlog/spdlog.h>

#include "net/network_out_block.h"
#include "sim/input_error.h"

namespace pheagle::net {

NetworkChannels::NetworkChannels(Simulation& sim) : sim_(sim) {
  for (const HostBindingSlot& h : sim.diagram().host_bindings(NetworkOutBlock::kHostKind)) {
    // Only NetworkOutBlock declares this kind of binding.
    const auto& block = static_cast<const NetworkOutBlock&>(*h.block);
    try {
      channels_.push_back(block.open_channel());
    } catch (const std::exception& e) {
      for (const auto& s : slots_) sim_.bind_host(s, nullptr);
      throw InputError(SourcePlace{}, "network block '" + block.name() + "'", "an address this machine can send to",
                       e.what());
    }
    slots_.push_back(h);
    sim.bind_host(h, channels_.back().get());
    spdlog::info("network: {} ('{}')", channels_.back()->describe(), block.name());
  }
}

NetworkChannels::~NetworkChannels() {
  for (const auto& s : slots_) sim_.bind_host(s, nullptr);
}

}  // namespace pheagle::net
