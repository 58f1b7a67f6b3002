#pragma once
// Every block type the scenario language knows: how to make one from its
// TOML table, and its help text (the thesis had a help file per block).
// `pheagle blocks` lists them; `pheagle help TYPE` builds the example and
// prints its declared ports, states and parameters beside the prose here, so
// the help cannot drift from the code.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/config.h"

namespace pheagle {

// What a factory may need besides its own table.
struct LoadContext {
  std::filesystem::path scenario_dir;   // for relative file names
  std::filesystem::path aircraft_dir;   // the project's aircraft/ folder
  double dt_s = 0.01;                   // the base step
};

// A model file a scenario or a block names (a SAD, an included model): in
// the aircraft folder, then beside the scenario, then as written; when the
// LoadContext names no aircraft folder (help, tests), the project's own
// aircraft/ too. The one look-up, so every file is found the same way.
std::optional<std::filesystem::path> find_model_file(const std::filesystem::path& name, const LoadContext& load);

using BlockMaker =
    std::function<std::unique_ptr<Block>(const std::string& name, const Config& params,
                                         const LoadContext& load)>;

struct BlockType {
  std::string type;       // scenario name, e.g. "pid"
  std::string category;   // "flight model", "control", "source", "linear", "io"
  std::string summary;    // one line
  std::string equations;  // the math, in plain text
  std::string example;    // TOML body of a params table that builds a valid instance
  BlockMaker make;
};

class BlockRegistry {
 public:
  void add(BlockType type);  // asserts the name is new
  const BlockType* find(std::string_view type) const;
  std::vector<const BlockType*> all() const;  // sorted by category then name

 private:
  std::map<std::string, BlockType, std::less<>> types_;
};

}  // namespace pheagle
