#pragma once
// Instructor commands, handed from the UI thread to the sim thread and
// applied between steps (never inside one): pause, resume, reset to the
// initial condition, snapshot and restore, a live parameter change,
// parameter reset, reposition, time scale, recorder start/stop, stop,
// stick forces off and on.
//
// The queue is a fixed-capacity ring with one consumer, the sim thread,
// whose pop() never locks or waits. Producers (the window thread, the flight
// director between flights, a test) take a mutex among themselves, so
// several may push; none of them is the real-time thread. A Command is
// plain data (names in fixed arrays, at most kMaxValues numbers), so neither
// side allocates and nothing is freed on the sim thread. push() fails (false)
// when the ring is full rather than waiting: the UI shows it and retries.
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <mutex>
#include <span>
#include <string>
#include <string_view>

namespace pheagle {

enum class CommandKind {
  kPause, kResume, kTogglePause, kReset, kSnapshot, kRestore,
  kSetParam, kResetParams, kReposition, kTimeScale, kStop,
  kRecordStart, kRecordStop, kRecordToggle,
  kForcesOff, kForcesOn  // stick forces ramp to zero and stay there / ramp in again
};

struct Command {
  static constexpr int kMaxValues = 16;
  static constexpr int kNameSize = 64;

  CommandKind kind = CommandKind::kPause;
  int slot = 0;  // snapshot / restore slot, 0 .. FlightSession::kSnapshotSlots-1
  std::array<char, kNameSize> block{}, param{};  // set_param (NUL-terminated)
  int num_values = 0;
  std::array<double, kMaxValues> values{};
  // Reposition: NaN = keep.
  double alt_ft = NAN, vt_fps = NAN, heading_rad = NAN;
  double time_scale = 1;

  static Command simple(CommandKind k);
  static Command snapshot(int slot);
  static Command restore(int slot);
  // Truncates nothing silently: names or value counts beyond the limits
  // return a command whose kind is kSetParam with num_values = -1, which the
  // session reports as an error instead of applying.
  static Command set_param(std::string_view block, std::string_view param, std::span<const double> values);
  static Command reposition(double alt_ft, double vt_fps, double heading_rad);
  static Command scale_time(double time_scale);

  std::string_view block_name() const { return block.data(); }
  std::string_view param_name() const { return param.data(); }
  std::string describe() const;
};

// Where a producer sends commands: the queue itself in process, or a
// network client that carries them to a queue on another machine (the
// instructor panel draws against either).
class CommandSink {
 public:
  virtual ~CommandSink() = default;
  // false when the command could not be taken (queue full, not connected).
  virtual bool push(const Command& c) = 0;
};

class CommandQueue : public CommandSink {
 public:
  static constexpr std::size_t kCapacity = 64;
  // Producer thread.
  bool push(const Command& c) override;
  // Consumer thread: false when empty.
  bool pop(Command* out);
  std::size_t size() const;

 private:
  std::mutex producers_;  // serializes push() only
  std::array<Command, kCapacity> ring_{};
  alignas(64) std::atomic<std::size_t> head_{0};  // next to write (producer)
  alignas(64) std::atomic<std::size_t> tail_{0};  // next to read (consumer)
};

}  // namespace pheagle
