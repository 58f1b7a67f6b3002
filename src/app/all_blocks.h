#pragma once
// The registry with every block of the program: each family (fdm, control,
// sources, io) registers its own types, so adding a block touches its
// family's file only. The framework (sim/) knows none of them.
#include "sim/block_registry.h"

namespace pheagle {

const BlockRegistry& all_blocks();

}  // namespace pheagle
