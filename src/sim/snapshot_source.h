#pragma once
// Fills a VehicleSnapshot from a diagram's signals: the aircraft block's
// outputs by their standard names (the 6-DOF and the kinematics block use
// the same ones, so a linear model flies in the renderer too) and the
// control inputs as the aircraft sees them. Signals a model lacks keep
// their defaults. Signal offsets are resolved once (they are the same in
// every context of the diagram); fill() copies numbers only.
#include <string>
#include <vector>

#include "sim/simulation.h"
#include "sim/vehicle_snapshot.h"

namespace pheagle {

class SnapshotSource {
 public:
  // `vehicle` is the block whose outputs describe the airplane ("aircraft");
  // `air`, when the diagram has it, the atmosphere whose speed of sound
  // gives the Mach number.
  SnapshotSource(const Diagram& diagram, const std::string& vehicle,
                 const std::string& air = "atmosphere");
  void fill(const Simulation& sim, VehicleSnapshot* s) const;
  bool has_attitude() const { return has_attitude_; }

 private:
  struct Field {
    int offset;  // in Context::signals
    double VehicleSnapshot::*target;
    int element;
  };
  std::vector<Field> fields_;
  int sound_speed_offset_ = -1;
  bool has_attitude_ = false;
};

}  // namespace pheagle
