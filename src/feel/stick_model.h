#pragma once
// stick_model: the simulated cab's stick (or pedals) for the loader and batch
// runs, a mass-spring-damper between travel stops, moved by the torque
// motor's commanded force and the pilot's force. With it the whole force
// loop (pilot force -> stick motion -> command -> aircraft -> feedback
// force) runs without hardware; the pilot's force comes from the cab's force
// channel or, in batch, a canned source.
//
// @system stick_model
//   input  motor_force_lbf [1] lbf  the feel's commanded force (feel_axis.force_lbf)
//   input  pilot_force_lbf [1] lbf  the pilot's force on the grip (optional)
//   output position        [1] "1"  deflection, -1..1 of full travel
//   output rate_1ps        [1] ""   velocity, full travels per second
// Continuous states: position, rate_1ps.
// Equations (m, k, c per full travel: the grip's mass, the mechanism's own
// centring spring and friction-free damping):
//   position' = rate
//   m rate'   = motor_force + pilot_force - k position - c rate
// Stops: position is held to [-1, 1]; at a stop the rate into it is zeroed.
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct StickModelParams {
  double mass_lbf_s2_per_travel = 0.02;
  double spring_lbf_per_travel = 0;
  double damping_lbf_s_per_travel = 0;
  double initial_position = 0;
};

class StickModelBlock final : public Block {
 public:
  StickModelBlock(std::string name, const StickModelParams& p);
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void project_state(double* x) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  InputPort motor_, pilot_;
  OutputPort position_, rate_;
  Param mass_, spring_, damping_, initial_;
  enum State { kPosition, kRate };
};

BlockType stick_model_block_type();

}  // namespace pheagle
