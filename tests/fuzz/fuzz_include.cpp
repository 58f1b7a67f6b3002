// Include and subsystem files: the fuzzed text is the file a fixed
// scenario includes as a model and uses as a subsystem.
#include "fuzz_support.h"
#include "app/scenario.h"
#include "sim/simulation.h"

namespace {
const char* const kScenarios[] = {
    "[sim]\ndt_s = 0.01\nduration_s = 1\n[blocks.m]\ninclude = \"FILE\"\n",
    "[sim]\ndt_s = 0.01\nduration_s = 1\n[blocks.k]\ntype = \"constant\"\nvalue = 1\n"
    "[blocks.s]\ntype = \"subsystem\"\nfile = \"FILE\"\n",
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const auto file = pheagle::fuzz::scratch_file("included.toml");
  pheagle::fuzz::write_file(file, pheagle::fuzz::text_of(data + 1, size - 1));
  std::string scenario = kScenarios[data[0] % 2];
  scenario.replace(scenario.find("FILE"), 4, file.string());
  return pheagle::fuzz::expect_only_input_errors([&] {
    pheagle::Scenario sc = pheagle::load_scenario_text(scenario, "fuzz.toml", file.parent_path(), {});
    pheagle::Simulation sim(std::move(sc.diagram), sc.solver);
    sim.initialize();
    for (int k = 0; k < 20 && sim.step(); ++k) {
    }
  });
}
