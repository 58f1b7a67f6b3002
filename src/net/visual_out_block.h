#pragma once
// visual_out: the PhEagle visual-channel datagram (net/visual_datagram.h,
// PHEV v1, 272 bytes) once a step to one address: unicast, broadcast (x.x.x.255
// or 255.255.255.255) or multicast (224..239.x.x.x), for `pheagle view
// --listen`. Parameters (TOML, read at load):
//   send       "HOST:PORT" (required), e.g. "127.0.0.1:5700", "239.1.2.3:5700"
//   source_id  which aircraft this is (0..65535, default 1), so a view can
//              tell formation partners and a replay beside the live flight apart
// `every = N` sends every Nth step.
#include "sim/block_registry.h"

namespace pheagle::net {

BlockType visual_out_block_type();

}  // namespace pheagle::net
