#pragma once
// The sim thread's copy of a run for readers on other threads (the
// instructor server streaming subscribed signals): after every tick the
// flight loop publishes its status and the whole signal array; a reader
// takes the newest whole copy, never half of two. A triple buffer like
// sim/latest_value.h, but its frames are sized once, from the diagram, so
// publishing copies numbers and allocates nothing. One writer, one reader.
#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

namespace pheagle {

// What a remote instructor sees of the flight loop (app/flight_session.h's
// FlightStats, the part that matters off the machine).
struct MirrorStatus {
  double time_s = 0;
  long step = 0;
  bool paused = false, frozen = false, crashed = false, recording = false;
  double time_scale = 1;
  double lateness_p99_us = 0;
  long overruns = 0, commands_applied = 0, command_errors = 0, record_rows = 0;
  std::array<char, 160> message{};  // the last command's result
};

class SignalMirror {
 public:
  struct Frame {
    std::uint64_t serial = 0;  // 0 = nothing published yet
    MirrorStatus status;
    std::vector<double> values;  // the run's signal array (Context::signals)
  };
  explicit SignalMirror(std::size_t num_values);

  // Writer (the sim thread): copies; values beyond the sized count are cut.
  void publish(const MirrorStatus& status, std::span<const double> values);
  // Reader: the newest frame (the previous one again when nothing new came);
  // valid until the reader's next call.
  const Frame& read();
  std::size_t size() const { return frames_[0].values.size(); }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  std::array<Frame, 3> frames_;
  std::uint64_t serial_ = 0;
  std::uint8_t write_ = 0, read_ = 1;
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace pheagle
