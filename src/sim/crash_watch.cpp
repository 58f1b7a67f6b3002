#include "sim/crash_watch.h"

#include <fmt/format.h>

#include "sim/diagram.h"

namespace pheagle {

CrashWatch::CrashWatch(const Simulation& sim) {
  for (const SignalSlot& s : sim.diagram().outputs_meaning(OutputMeaning::crashed_flag)) {
    const auto dot = s.name.rfind('.');
    flags_.push_back(Flag{sim.ref(s).data, s.name.substr(0, dot), s.name.substr(dot + 1)});
  }
}

bool CrashWatch::rose() {
  bool up = false;
  for (const Flag& f : flags_) up |= *f.value != 0;
  const bool first = up && !crashed_;
  crashed_ = up;
  return first;
}

std::string CrashWatch::describe(const Simulation& sim) const {
  for (const Flag& f : flags_) {
    if (*f.value == 0) continue;
    std::string what = f.port.ends_with("_flag") ? f.port.substr(0, f.port.size() - 5) : f.port;
    for (char& ch : what)
      if (ch == '_') ch = ' ';
    std::string numbers;
    if (const Block* b = sim.diagram().find_block(f.block)) {
      for (const auto& o : b->outputs()) {
        if (o.size != 1 || o.name == f.port || o.name.ends_with("_flag")) continue;
        const double v = sim.signal(f.block + "." + o.name).data[0];
        numbers += fmt::format("{}{} = {:.6g}", numbers.empty() ? "" : ", ", o.name, v);
      }
    }
    return fmt::format("{} at t = {:.3f} s ({}) [{}]", what, sim.time_s(), numbers, f.block);
  }
  return "";
}

}  // namespace pheagle
