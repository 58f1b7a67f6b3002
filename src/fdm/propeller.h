#pragma once
// propeller: an engine and propeller as a thrust force, so a full throttle
// gives real static thrust (the take-off roll) and thrust falls with speed at
// constant power (the climb), which the 6-DOF's own trim-drag thrust law
// (fdm/sixdof_model.h) cannot give. Feed its force_body_lbf to the 6-DOF's
// force_body_lbf input (through a `sum` with other forces) and set the
// 6-DOF's `thrust_model = "none"`.
//
// @system propeller
//   Inputs (feedthrough):
//     throttle (1, "1")                    0 idle .. 1 full (clamped)
//     vt_fps (1, ft/s)                     true airspeed (the 6-DOF's vt_fps)
//     density_slugft3 (1, slug/ft^3, optional)  air density; unconnected
//                                          (0) = sea level, no power lapse
//   Direct outputs:
//     thrust_lbf (1, lbf)                  T
//     force_body_lbf (3, lbf)              (T, 0, 0): along body x, through the cg
//     power_hp (1, hp)                     the engine's shaft power P at this throttle
//   Equations:
//     sigma = rho / 0.0023769 (1 when rho = 0), lapse = max(0, 1.132 sigma - 0.132)
//       (Gagg and Ferrar's piston-engine power lapse, NACA TN 504, 1934)
//     P = power_hp lapse,  T0 = static_thrust_lbf lapse^(2/3) sigma^(1/3)
//       (momentum theory: static thrust ~ (rho A P^2)^(1/3))
//     T = throttle min(T0, efficiency 550 P / V)    (T0 at V <= 0)
//   Params (all tunable): static_thrust_lbf, power_hp (full-throttle power at
//     sea level), efficiency (propulsive efficiency at speed, 0..1).
//   No states.
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct PropellerParams {
  double static_thrust_lbf = 0;
  double power_hp = 0;
  double efficiency = 0.8;
};

// The parameters of a propeller table (the block's keys, or a model file
// such as aircraft/navion_propeller.toml that the 6-DOF reads): checked, with
// file:line on bad input. Reads static_thrust_lbf, power_hp, efficiency (0.8).
PropellerParams parse_propeller_params(const Config& p);

// The thrust law above, for the block and for tests.
double propeller_thrust_lbf(const PropellerParams& p, double throttle, double vt_fps,
                            double density_slugft3);

class PropellerBlock final : public Block {
 public:
  PropellerBlock(std::string name, const PropellerParams& params);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  InputPort throttle_, vt_, rho_;
  OutputPort thrust_, force_, power_;
  Param static_thrust_, power_hp_, efficiency_;  // tunable: read from the context
};

BlockType propeller_block_type();

}  // namespace pheagle
