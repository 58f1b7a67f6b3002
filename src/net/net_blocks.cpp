// The network block family: sinks that publish the vehicle's state.
#include "net/dis_block.h"
#include "net/flightgear_out_block.h"
#include "net/visual_out_block.h"

namespace pheagle {

void register_net_blocks(BlockRegistry& registry) {
  registry.add(net::visual_out_block_type());
  registry.add(net::flightgear_out_block_type());
  registry.add(net::dis_block_type());
}

}  // namespace pheagle
