#pragma once
// `pheagle blocks` and `pheagle help` for the scenario keys that compose
// blocks rather than being one: `type = "subsystem"` (a group of blocks in a
// file, used as one block, its parameters changed with `set`) and `include`
// (a block's parameters from a model file). They are handled by the scenario
// loader, not registered block types, so their help is written here.
#include <string_view>

namespace pheagle::cli {

struct CompositionHelp {
  std::string_view name;     // "subsystem", "include", "set"
  std::string_view summary;  // one line for `pheagle blocks`
  std::string_view text;     // `pheagle help NAME`
};

// Every entry; nullptr from find when `name` is none of them.
const CompositionHelp* find_composition_help(std::string_view name);
const CompositionHelp* composition_help_begin();
const CompositionHelp* composition_help_end();

}  // namespace pheagle::cli
