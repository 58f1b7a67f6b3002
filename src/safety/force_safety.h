#pragma once
// The force safety of one process: the stage (safety/force_safety_stage.h)
// in front of the outputs and their watchdog (safety/force_outputs.h). The
// flight binds it to the diagram's force_safety block (host binding
// "force_safety"), whose update calls step() once a sim step; when the sim
// does not step (paused, crashed, frozen, after the loop ended) the flight
// calls tick_idle() instead, so the ramps go on in every state.
//
// dt of the stage: with `wall_clock` the monotonic time since the last step
// (a real-time flight: the 100 ms are wall-clock milliseconds whatever the
// time scale or the overruns), else the sim step `dt_s` (batch runs, where
// the trace is in sim time).
//
// ramp_to_zero() is for the exit paths, where no loop is left: it holds
// `cause`, steps the stage every dt_s (sleeping in wall-clock mode) until
// the outputs are zero, at most ramp_out_s + one step, and returns.
#include <cstdint>

#include "safety/force_outputs.h"
#include "safety/force_safety_stage.h"

namespace pheagle::safety {

class ForceSafety {
 public:
  ForceSafety(const ForceLimits& limits, double dt_s, bool wall_clock,
              double watchdog_timeout_s = kWatchdogTimeoutS);

  // An exit without a ramp (an exception unwinding past the flight) ramps
  // here; then the outputs write zero. The sinks must outlive this object.
  ~ForceSafety();
  ForceSafety(const ForceSafety&) = delete;
  ForceSafety& operator=(const ForceSafety&) = delete;

  void add_sink(ForceSink* sink) { outputs_.add_sink(sink); }
  void set_wall_clock(bool wall_clock) { wall_clock_ = wall_clock; }
  void start_watchdog() { outputs_.start_watchdog(); }

  const SafeForces& step(const AxisValues& command_lbf);
  const SafeForces& tick_idle() { return step(last_command_lbf_); }
  void ramp_to_zero(StopCause cause);

  void hold(StopCause c) { stage_.hold(c); }
  void release(StopCause c) { stage_.release(c); }
  void interrupt(StopCause c) { stage_.interrupt(c); }

  const ForceSafetyStage& stage() const { return stage_; }
  const SafeForces& output() const { return stage_.output(); }
  long watchdog_trips() const { return outputs_.watchdog_trips(); }
  double dt_s() const { return dt_s_; }

 private:
  double next_dt_s();

  ForceSafetyStage stage_;
  ForceOutputs outputs_;
  const double dt_s_;
  bool wall_clock_;
  std::int64_t last_ns_ = 0;
  AxisValues last_command_lbf_{};
};

}  // namespace pheagle::safety
