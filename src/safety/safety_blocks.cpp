// Registers the safety layer's block types with the scenario language.
#include "safety/force_safety_block.h"
#include "sim/block_registry.h"

namespace pheagle {

void register_safety_blocks(BlockRegistry& registry) { registry.add(safety::force_safety_block_type()); }

}  // namespace pheagle
