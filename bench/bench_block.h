#pragma once
// A block built from its TOML parameters through the registry, as a scenario
// builds it (dt 0.01 s), for benchmarks that wire diagrams by hand.
#include <memory>
#include <string>

#include "app/all_blocks.h"
#include "sim/block_registry.h"
#include "sim/config.h"

namespace pheagle::bench {

inline std::unique_ptr<Block> make_block(const std::string& type, const std::string& name,
                                         const std::string& toml) {
  Config c = Config::parse(toml, "bench");
  LoadContext load;
  load.dt_s = 0.01;
  auto b = all_blocks().find(type)->make(name, c, load);
  c.check_all_used();
  return b;
}

}  // namespace pheagle::bench
