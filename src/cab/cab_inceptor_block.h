#pragma once
// cab_inceptor: the cab's stick, pedals and throttles (the A/D card, read
// by the cab station once a step) as a block that replaces the joystick
// block in any scenario: the same trim inputs, the same surface outputs,
// the same declared stick and connection meanings.
//
// @system cab_inceptor
//   Inputs (optional, feedthrough; unconnected read 0): trim_elevator_rad,
//     trim_aileron_rad, trim_rudder_rad (rad), trim_throttle ("1")
//   Direct outputs (s_e, s_a, s_r: the cab file's pitch_command_nd,
//   roll_command_nd, yaw_command_nd, already calibrated, negated and smoothed):
//     elevator_rad = trim_elevator_rad + elevator_max_rad s_e
//     aileron_rad  = trim_aileron_rad  + aileron_max_rad  s_a
//     rudder_rad   = trim_rudder_rad   - rudder_max_rad   s_r
//     throttle     = (right_throttle_nd + left_throttle_nd)/2 once the
//                    station has delivered a scan and throttle_from_levers
//                    = 1, else trim_throttle (as the joystick's lever)
//   State outputs ("1"; a channel the cab file lacks reads 0):
//     stick (3)           s_e, s_a, s_r              OutputMeaning::inceptor_stick
//     connected_flag      1 while the station delivers fresh scans
//                                                    OutputMeaning::inceptor_connected
//     fault_flag          1 while a card times out or the I/O node is silent
//                         (the controls hold their last values)
//     throttles (2)       right, left lever
//     forces (3)          pitch, roll, yaw force (the stick computer's)
//     trims (5)           pitch trim deflection, pitch trim position, roll
//                         trim deflection, roll trim position, yaw trim position
//     velocities (3)      pitch, roll, yaw stick velocity
//   Discrete states: the 16 A/D values, connected, fault, levers_valid: each
//     update runs the station's A/D phase (CabStation::read_inputs) and
//     copies the scan (zero-order hold over the step).
//   Host binding "cab_station" (cab/cab_station.h): unbound, the block holds
//     centre and reports connected_flag 0.
#include <memory>
#include <string>

#include "cab/cab_definition.h"
#include "cab/cab_station_user.h"
#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle::cab {

struct CabInceptorLimits {
  double elevator_max_rad, aileron_max_rad, rudder_max_rad;
  bool throttle_from_levers;
};

class CabInceptorBlock final : public Block, public CabStationUser {
 public:
  CabInceptorBlock(std::string name, std::shared_ptr<const CabDefinition> cab, CabInceptorLimits limits);

  void calc_state_outputs(const BlockContext& c) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;
  const std::shared_ptr<const CabDefinition>& cab_definition() const override { return cab_; }
  bool reads_inputs() const override { return true; }
  bool writes_outputs() const override { return false; }

 private:
  // Index of each named A/D channel in the discrete states (-1: not in the cab file).
  enum Channel { kPitch, kRoll, kYaw, kRightThrottle, kLeftThrottle, kPitchForce, kRollForce, kYawForce,
                 kPitchTrimDeflection, kPitchTrimPosition, kRollTrimDeflection, kRollTrimPosition,
                 kYawTrimPosition, kPitchVelocity, kRollVelocity, kYawVelocity, kNumChannels };
  double value(const double* xd, Channel ch) const;

  std::shared_ptr<const CabDefinition> cab_;
  std::array<int, kNumChannels> index_{};
  int connected_state_ = 0, fault_state_ = 0, levers_state_ = 0;
  bool throttle_from_levers_ = true;
  InputPort trim_elevator_, trim_aileron_, trim_rudder_, trim_throttle_;
  OutputPort elevator_, aileron_, rudder_, throttle_, stick_, connected_, fault_, throttles_, forces_, trims_,
      velocities_;
  Param elevator_max_, aileron_max_, rudder_max_;
  HostBinding station_;
};

BlockType cab_inceptor_block_type();

// The cab file a cab block names (`cab_file`, default the shipped
// cab/pheagle2.toml), found like every model file; loaded and checked once.
std::shared_ptr<const CabDefinition> load_block_cab_file(const Config& p, const LoadContext& load);

}  // namespace pheagle::cab
