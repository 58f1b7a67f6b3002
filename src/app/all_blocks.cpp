// The one list of block families. Each family registers its own types in its
// own file, so adding a block touches its family's file only.
#include "app/all_blocks.h"

namespace pheagle {

void register_flight_model_blocks(BlockRegistry& registry);  // fdm/flight_model_blocks.cpp
void register_linear_blocks(BlockRegistry& registry);        // fdm/linear_blocks.cpp
void register_control_blocks(BlockRegistry& registry);       // control/control_blocks.cpp
void register_source_blocks(BlockRegistry& registry);        // sources/source_blocks.cpp
void register_io_blocks(BlockRegistry& registry);            // io/io_blocks.cpp
void register_feel_blocks(BlockRegistry& registry);          // feel/feel_blocks.cpp
void register_net_blocks(BlockRegistry& registry);           // net/net_blocks.cpp
void register_cab_blocks(BlockRegistry& registry);           // cab/cab_blocks.cpp
void register_safety_blocks(BlockRegistry& registry);        // safety/safety_blocks.cpp

const BlockRegistry& all_blocks() {
  static const BlockRegistry registry = [] {
    BlockRegistry r;
    register_flight_model_blocks(r);
    register_linear_blocks(r);
    register_control_blocks(r);
    register_source_blocks(r);
    register_io_blocks(r);
    register_feel_blocks(r);
    register_net_blocks(r);
    register_cab_blocks(r);
    register_safety_blocks(r);
    return r;
  }();
  return registry;
}

}  // namespace pheagle
