#pragma once
// The force commands that may reach an output (the cab's force D/A channels
// through the cab station, the I/O node, an SDL haptic device): only the
// force safety stage (safety/force_safety_stage.h) can make a SafeForces
// with a non-zero force, because its one value constructor is private and
// the stage is its only friend. Every output sink takes a SafeForces
// (safety/force_sink.h), so no code path can command a force that did not
// pass the stage's limit, rate limit and ramps: safe by construction.
// Zero is always safe, so anyone may make zero() (the watchdog does).
#include <array>
#include <cstdint>

namespace pheagle::safety {

// The three force axes of the cab's stick and pedals, in this order
// everywhere (ports, CSV columns, D/A channels): pitch (stick fore-aft,
// + = pull), roll (stick lateral, + = right), yaw (pedals, + = right).
enum class ForceAxis { pitch = 0, roll = 1, yaw = 2 };
inline constexpr int kForceAxes = 3;
using AxisValues = std::array<double, kForceAxes>;

class SafeForces {
 public:
  static SafeForces zero() { return SafeForces(); }

  // The force per axis (lbf) and the same as a fraction of the axis's
  // maximum (-1 .. 1): the normalized command a D/A channel is scaled from.
  const AxisValues& force_lbf() const { return force_lbf_; }
  const AxisValues& command_norm() const { return command_norm_; }
  double force_lbf(ForceAxis a) const { return force_lbf_[static_cast<std::size_t>(a)]; }
  double command_norm(ForceAxis a) const { return command_norm_[static_cast<std::size_t>(a)]; }
  bool is_zero() const { return force_lbf_ == AxisValues{} ; }
  // Counts the stage's outputs (0 = made by zero()): a sink may tell a fresh
  // command from a repeated one.
  std::uint64_t sequence() const { return sequence_; }

 private:
  friend class ForceSafetyStage;
  SafeForces() = default;
  SafeForces(const AxisValues& force_lbf, const AxisValues& command_norm, std::uint64_t sequence)
      : force_lbf_(force_lbf), command_norm_(command_norm), sequence_(sequence) {}

  AxisValues force_lbf_{};
  AxisValues command_norm_{};
  std::uint64_t sequence_ = 0;
};

}  // namespace pheagle::safety
