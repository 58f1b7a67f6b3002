#include "app/force_safety_binding.h"

#include <cmath>

#include <fmt/format.h>

#include "safety/force_safety_block.h"
#include "sim/input_error.h"

namespace pheagle {

std::unique_ptr<safety::ForceSafety> make_force_safety(Simulation& sim, bool wall_clock) {
  const std::vector<HostBindingSlot> slots = sim.diagram().host_bindings("force_safety");
  if (slots.empty()) return nullptr;
  if (slots.size() > 1)
    throw InputError(SourcePlace{}, "force_safety blocks", "one (every force output goes through one stage)",
                     fmt::format("{} ('{}', '{}', ...)", slots.size(), slots[0].block->name(), slots[1].block->name()));
  const std::string& name = slots[0].block->name();
  const safety::ForceLimits limits =
      safety::force_limits_of(sim.param(name, "max_force_lbf"), sim.param(name, "rate_limit_lbf_per_s"),
                              sim.param(name, "ramp_out_s")[0], sim.param(name, "ramp_in_s")[0]);
  auto forces = std::make_unique<safety::ForceSafety>(limits, sim.dt_s(), wall_clock);
  sim.bind_host(slots[0], forces.get());
  return forces;
}

void ForceWindDown::begin(int stop_signal, bool frozen) {
  using safety::StopCause;
  forces_.hold(stop_signal ? StopCause::signal : frozen ? StopCause::non_finite : StopCause::stop);
  // The ramp takes ramp_out_s of the stage's clock; a bound on the steps in
  // case a tick is shorter than dt (a fast time scale): never endless.
  left_ = 4 * static_cast<int>(std::ceil(forces_.stage().limits().ramp_out_s / forces_.dt_s())) + 4;
}

bool ForceWindDown::more() {
  if (left_-- <= 0) return false;
  // The step that wrote zero is already recorded: its row shows the zero
  // (the block's outputs hold what was written during the step before).
  return !(forces_.output().is_zero() && !forces_.stage().ramping_out());
}

}  // namespace pheagle
