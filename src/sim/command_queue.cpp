#include "sim/command_queue.h"

#include <algorithm>

#include <fmt/format.h>

namespace pheagle {

Command Command::simple(CommandKind k) {
  Command c;
  c.kind = k;
  return c;
}

Command Command::snapshot(int slot) {
  Command c = simple(CommandKind::kSnapshot);
  c.slot = slot;
  return c;
}

Command Command::restore(int slot) {
  Command c = simple(CommandKind::kRestore);
  c.slot = slot;
  return c;
}

Command Command::set_param(std::string_view block, std::string_view param, std::span<const double> values) {
  Command c = simple(CommandKind::kSetParam);
  if (block.size() >= kNameSize || param.size() >= kNameSize || values.size() > kMaxValues) {
    c.num_values = -1;
    return c;
  }
  std::copy(block.begin(), block.end(), c.block.begin());
  std::copy(param.begin(), param.end(), c.param.begin());
  c.num_values = static_cast<int>(values.size());
  std::copy(values.begin(), values.end(), c.values.begin());
  return c;
}

Command Command::reposition(double alt_ft, double vt_fps, double heading_rad) {
  Command c = simple(CommandKind::kReposition);
  c.alt_ft = alt_ft;
  c.vt_fps = vt_fps;
  c.heading_rad = heading_rad;
  return c;
}

Command Command::scale_time(double time_scale) {
  Command c = simple(CommandKind::kTimeScale);
  c.time_scale = time_scale;
  return c;
}

std::string Command::describe() const {
  switch (kind) {
    case CommandKind::kPause: return "pause";
    case CommandKind::kResume: return "resume";
    case CommandKind::kTogglePause: return "pause/resume";
    case CommandKind::kRecordStart: return "record start";
    case CommandKind::kRecordStop: return "record stop";
    case CommandKind::kRecordToggle: return "record start/stop";
    case CommandKind::kReset: return "reset";
    case CommandKind::kSnapshot: return fmt::format("snapshot {}", slot);
    case CommandKind::kRestore: return fmt::format("restore {}", slot);
    case CommandKind::kSetParam: {
      std::string v;
      for (int i = 0; i < std::max(num_values, 0); ++i) v += fmt::format("{}{:g}", i ? ", " : "", values[static_cast<size_t>(i)]);
      return fmt::format("set {}.{} = [{}]", block_name(), param_name(), v);
    }
    case CommandKind::kResetParams: return "reset parameters";
    case CommandKind::kReposition: return fmt::format("reposition alt {:g} ft, vt {:g} ft/s, heading {:g} rad", alt_ft, vt_fps, heading_rad);
    case CommandKind::kTimeScale: return fmt::format("time scale {:g}", time_scale);
    case CommandKind::kStop: return "stop";
    case CommandKind::kForcesOff: return "forces off";
    case CommandKind::kForcesOn: return "forces on";
  }
  return "?";
}

bool CommandQueue::push(const Command& c) {
  std::lock_guard<std::mutex> lock(producers_);
  const std::size_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= kCapacity) return false;
  ring_[head % kCapacity] = c;
  head_.store(head + 1, std::memory_order_release);
  return true;
}

bool CommandQueue::pop(Command* out) {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return false;
  *out = ring_[tail % kCapacity];
  tail_.store(tail + 1, std::memory_order_release);
  return true;
}

std::size_t CommandQueue::size() const {
  return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
}

}  // namespace pheagle
