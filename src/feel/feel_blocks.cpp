// Registers the feel family's block types with the scenario language.
#include "feel/feel_axis.h"
#include "feel/stick_model.h"
#include "feel/stick_shaker.h"
#include "sim/block_registry.h"

namespace pheagle {

void register_feel_blocks(BlockRegistry& registry) {
  for (BlockType (*type)() : {feel_axis_block_type, stick_shaker_block_type, stick_model_block_type})
    registry.add(type());
}

}  // namespace pheagle
