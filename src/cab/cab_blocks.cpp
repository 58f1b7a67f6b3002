// Registers the cab family's block types (cab_inceptor, cab_instruments).
#include "cab/cab_inceptor_block.h"
#include "cab/cab_instruments_block.h"
#include "sim/block_registry.h"

namespace pheagle {

void register_cab_blocks(BlockRegistry& registry) {
  registry.add(cab::cab_inceptor_block_type());
  registry.add(cab::cab_instruments_block_type());
}

}  // namespace pheagle
