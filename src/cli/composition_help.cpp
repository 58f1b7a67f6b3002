#include "cli/composition_help.h"

#include <array>

namespace pheagle::cli {
namespace {

constexpr std::array<CompositionHelp, 3> kHelp{{
    {"subsystem", "a group of blocks in a file of its own, used as one block (type = \"subsystem\")",
     R"(subsystem (composition)
  A group of blocks in a TOML file of its own, used in a scenario as one block.

In the scenario:
  [blocks.pitch]
  type = "subsystem"
  file = "lib/helicopter_mfcs_axis.toml"   # beside the scenario
  inputs = { cmd = "pitch_cmd.y", rate = "heli.q_radps", att = "heli.theta_rad" }
  set = { "k_rate.k" = 0.846, "model_rate.tau_s" = 0.3 }   # inner parameters

In the subsystem file:
  [subsystem]
  inputs = { cmd = "", rate = "rad/s", att = { size = 1, unit = "rad" } }   # port = unit
  outputs = { control = "sum.y" }           # port = inner signal
  [blocks.sum] ...  inputs = { u1 = "in.cmd" }   # the subsystem's inputs are in.PORT

Inner blocks become NAME/inner in the flat diagram (one solver, one evaluation
order); signals are "pitch.control" outside. Subsystems nest up to 8 deep.
`set` overrides inner parameters by "block.parameter" (see `pheagle help set`).
Shipped example: scenarios/lib/helicopter_mfcs_axis.toml, used four times by
scenarios/fly_helicopter_35kt.toml.)"},
    {"include", "a block's parameters from a model file (include = \"navion_gear.toml\")",
     R"(include (composition)
  A block's parameters from a model file: aircraft/ first, then beside the
  scenario. Keys written in the block's own table override the file's.

  [blocks.gear]
  include = "navion_gear.toml"     # holds type = "ground_contact" and its data
  inputs = { alt_ft = "aircraft.alt_ft", ... }
  brake_mu = 0.5                   # overrides the file's value

Shipped examples: scenarios/fly_navion_runway.toml (navion_gear.toml,
navion_propeller.toml), scenarios/helicopter_lynx_mfcs.toml (lynx_hover.toml).)"},
    {"set", "inner parameters of a subsystem (set = { \"pid.kp\" = 2 })",
     R"(set (composition)
  In a [blocks.NAME] table with type = "subsystem": parameters of the blocks
  inside the subsystem file, by "block.parameter", overriding the file.

  set = { "k_att.k" = 3.54, "model_rate.tau_s" = "300 ms" }

Values take units as anywhere else. An unknown block or parameter is an
error that names the subsystem file.)"},
}};

}  // namespace

const CompositionHelp* find_composition_help(std::string_view name) {
  for (const auto& h : kHelp)
    if (h.name == name) return &h;
  return nullptr;
}
const CompositionHelp* composition_help_begin() { return kHelp.data(); }
const CompositionHelp* composition_help_end() { return kHelp.data() + kHelp.size(); }

}  // namespace pheagle::cli
