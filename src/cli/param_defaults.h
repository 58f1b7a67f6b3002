#pragma once
// What `pheagle help TYPE` says of each parameter's default, found from the
// code rather than written beside it: the block is built from its example
// without the parameter's key; the value it then declares is the default,
// and a build that fails without the key means the key is required.
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle::cli {

// "default 1", "default -inf", "default 0.4363 (25 deg)", "required", or for
// a parameter no key sets (derived at load) "derived".
std::string param_default_text(const BlockType& type, const ParamInfo& param, const LoadContext& load);

}  // namespace pheagle::cli
