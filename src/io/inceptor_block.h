#pragma once
// joystick / keyboard: the pilot's stick, pedals and throttle as a block, so
// a scenario can put a filter, a delay or a control law between the hands and
// the airplane.
//
// @system joystick (and keyboard: the same block, fed by the keyboard)
//   Inputs (optional, feedthrough; unconnected read 0): the trim each
//   control flies about (the fly scenarios wire the trim sources here)
//     trim_elevator_rad, trim_aileron_rad, trim_rudder_rad (rad), trim_throttle ("1")
//   Direct outputs:
//     elevator_rad = trim_elevator_rad + elevator_max_rad s_e + elevator_trim_max_rad t_e
//     aileron_rad  = trim_aileron_rad  + aileron_max_rad  s_a
//     rudder_rad   = trim_rudder_rad   - rudder_max_rad   s_r
//                    (a right pedal, s_r > 0, yaws the nose right: negative
//                    rudder in the SAD convention)
//     throttle     = throttle lever when the device has moved it, else trim_throttle
//   State outputs:
//     connected_flag ("1")  1 while a device delivers samples; 0 = holding
//                           the last controls (unplugged) or no device yet
//     stick (3, "1")        s_e, s_a, s_r: the normalized stick as sampled
//     sample_seq ("1")      sequence number of the sample in use
//     sample_time_s (s)     monotonic time of its device reading (latency)
//     brake ("1")           wheel brakes 0 .. 1 (B key, a held button): wire
//                           it to a ground_contact block's brake input
//   Discrete states (10): s_e, s_a, s_r, lever, lever_valid, t_e, connected,
//     seq, sample time, brake:
//     at each update the block copies the latest InceptorSample of its
//     channel (io/inceptor_channel.h) into them, so the sample holds for the
//     whole step (zero-order hold) and a snapshot/reset restores it.
//   Parameters (tunable; "feel" settings the instructor may change):
//     elevator_max_rad (25 deg), aileron_max_rad (15 deg), rudder_max_rad
//     (20 deg), elevator_trim_max_rad (10 deg)
//   Host binding "inceptor": the InceptorChannel samples come from. The
//   block itself is never told: the flight session binds the channel to
//   each run, Simulation::bind_host(slot, channel) for every slot of
//   Diagram::host_bindings("inceptor") (app/flight_session.h). An unbound
//   block holds centre and reports connected_flag 0.
#include <string>

#include "io/inceptor_channel.h"
#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct InceptorLimits {
  double elevator_max_rad, aileron_max_rad, rudder_max_rad, elevator_trim_max_rad;
};

class InceptorBlock final : public Block {
 public:
  InceptorBlock(std::string type, std::string name, InceptorLimits limits);

  void calc_state_outputs(const BlockContext& c) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;

  enum State { kSe, kSa, kSr, kLever, kLeverValid, kTe, kConn, kSeqState, kTimeState, kBrakeState, kNumStates };

 private:
  InputPort trim_elevator_, trim_aileron_, trim_rudder_, trim_throttle_;
  OutputPort elevator_, aileron_, rudder_, throttle_, connected_, stick_, seq_, sample_time_, brake_;
  Param elevator_max_, aileron_max_, rudder_max_, elevator_trim_max_;
  HostBinding channel_;  // "inceptor": bound per run by the flight session (see above)
};

BlockType joystick_block_type();
BlockType keyboard_block_type();

}  // namespace pheagle
