// `pheagle blocks` and `pheagle help TYPE`: the thesis's per-block help
// files. Ports, states and parameters are printed from an instance built
// from the type's example, so the help is what the code declares.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/composition_help.h"
#include "cli/param_defaults.h"
#include "cli/subcommands.h"
#include "app/all_blocks.h"
#include "sim/block_registry.h"
#include "app/scenario.h"

namespace pheagle::cli {

namespace {

int list_blocks() {
  std::string category;
  for (const auto* t : all_blocks().all()) {
    if (t->category != category) {
      category = t->category;
      fmt::print("\n{}:\n", category);
    }
    fmt::print("  {:<22} {}\n", t->type, t->summary);
  }
  fmt::print("\ncomposition (scenario keys, not block types):\n");
  for (auto* h = composition_help_begin(); h != composition_help_end(); ++h)
    fmt::print("  {:<22} {}\n", h->name, h->summary);
  fmt::print("\n`pheagle help TYPE` shows a block's ports, states, parameters and equations.\n");
  return 0;
}

int help_block(const std::string& type) {
  if (const CompositionHelp* h = find_composition_help(type)) {
    fmt::print("{}\n", h->text);
    return 0;
  }
  const BlockType* t = all_blocks().find(type);
  if (!t) throw InputError(SourcePlace{"pheagle help", 0, 0}, "block type", "a name from `pheagle blocks` (a block type, or subsystem, include, set)", "'" + type + "'");
  LoadContext load;
  load.aircraft_dir = default_aircraft_dir();
  load.scenario_dir = load.aircraft_dir;
  const Config example = Config::parse(t->example, "example of " + type);
  auto b = t->make("example", example, load);
  fmt::print("{} ({})\n  {}\n\n", t->type, t->category, t->summary);
  fmt::print("Inputs:\n");
  if (b->inputs().empty()) fmt::print("  (none)\n");
  for (const auto& p : b->inputs())
    fmt::print("  {:<18} size {:<2} {:<8} {}{}{}\n", p.name, p.size, p.unit.empty() ? "any" : p.unit,
               p.doc, p.feedthrough ? " [feedthrough]" : "", p.optional ? " [optional: zero]" : "");
  fmt::print("Outputs:\n");
  for (const auto& p : b->outputs())
    fmt::print("  {:<18} size {:<2} {:<8} {}{}\n", p.name, p.size, p.unit.empty() ? "any" : p.unit, p.doc,
               p.direct ? " [direct]" : "");
  if (!b->continuous_states().empty()) {
    fmt::print("Continuous states:");
    for (const auto& s : b->continuous_states()) fmt::print(" {}", s.name);
    fmt::print("\n");
  }
  if (!b->discrete_states().empty())
    fmt::print("Discrete states: {}\n", b->discrete_states().size());
  fmt::print("Parameters:\n");
  if (b->params().empty()) fmt::print("  (none declared)\n");
  // Unit "1": dimensionless, or in the units of the signals it joins (a gain).
  for (const auto& p : b->params())
    fmt::print("  {:<18} {:<10} {:<26} {}{}\n", p.name, p.unit.empty() ? "1" : p.unit,
               param_default_text(*t, p, load), p.doc, p.tunable ? " [tunable]" : "");
  fmt::print("\nEquations:\n{}\n\nExample:\n[blocks.my_{}]\ntype = \"{}\"\n{}\n", t->equations, type, type, t->example);
  return 0;
}

}  // namespace

void add_blocks_commands(CLI::App& app, std::function<int()>& action) {
  auto* blocks = app.add_subcommand("blocks", "List every block type a scenario can use");
  blocks->callback([&action] { action = list_blocks; });
  auto* help = app.add_subcommand("help", "Ports, units, states, parameters and equations of a block type");
  auto type = std::make_shared<std::string>();
  help->add_option("type", *type, "Block type (see `pheagle blocks`)")->required();
  help->callback([&action, type] { action = [type] { return help_block(*type); }; });
}

}  // namespace pheagle::cli
