#include "sim/subsystem_ports.h"

namespace pheagle {

SubsystemInputs::SubsystemInputs(std::string name, const std::vector<SubsystemPort>& ports)
    : Block("subsystem_inputs", std::move(name)) {
  for (const auto& p : ports) {
    const InputPort in = declare_input(p.name, p.size, p.unit, true, "subsystem input " + p.name);
    const OutputPort out =
        declare_output(p.name, p.size, p.unit, true, "subsystem input " + p.name + ", as seen inside");
    set_feedthrough(out, {in});
    ports_.push_back(Through{in, out, p.size});
  }
}

void SubsystemInputs::calc_direct_outputs(const BlockContext& c) const {
  for (const Through& t : ports_) {
    const double* u = c.in(t.in);
    double* y = c.out(t.out);
    for (int i = 0; i < t.size; ++i) y[i] = u[i];
  }
}

}  // namespace pheagle
