#pragma once
// The per-run channels of a simulation's publishing blocks: opens one for
// every "network_channel" host binding (net/network_out_block.h) and binds
// it to the run, so the blocks send from the next step on. The owner must
// outlive the steps (keep it beside the Simulation); unbinds on destruction.
//
// Usage:
//   NetworkChannels net(sim);          // throws InputError if an address cannot be opened
//   ... sim.step() ...                 // visual_out, flightgear_out, dis send
//   net.channels()[0]->counts()
#include <memory>
#include <vector>

#include "net/network_channel.h"
#include "sim/simulation.h"

namespace pheagle::net {

class NetworkChannels {
 public:
  explicit NetworkChannels(Simulation& sim);
  ~NetworkChannels();
  NetworkChannels(const NetworkChannels&) = delete;
  NetworkChannels& operator=(const NetworkChannels&) = delete;

  const std::vector<std::unique_ptr<NetworkChannel>>& channels() const { return channels_; }

 private:
  Simulation& sim_;
  std::vector<HostBindingSlot> slots_;
  std::vector<std::unique_ptr<NetworkChannel>> channels_;
};

}  // namespace pheagle::net
