#pragma once
// The instructor's line-delimited JSON protocol (issue 16 item 4), the
// parsing half: bytes from a TCP stream -> lines (with a length limit) ->
// requests, and the replies. The server that owns the socket, applies
// requests through the sim's command queue between steps and streams
// subscriptions comes later on the new block API; this part is pure.
//
// One JSON object per line ('\n'; a '\r' before it is ignored). Requests
// carry an optional integer "id" that the reply echoes:
//   {"id":1,"cmd":"pause"}          also resume, toggle_pause, reset,
//                                   reset_params, stop, record_start,
//                                   record_stop
//   {"id":2,"cmd":"snapshot","slot":0}            restore likewise
//   {"id":3,"cmd":"set_param","block":"pitch_pid","param":"kp","values":[0.8]}
//   {"id":4,"cmd":"reposition","alt_ft":5000,"vt_fps":200,"heading_deg":90}
//                                   (each of the three optional: absent = keep)
//   {"id":5,"cmd":"time_scale","scale":0.5}       0 < scale <= 100
//   {"id":6,"cmd":"flight","name":"navion_approach"}
//   {"id":7,"cmd":"forces_off","on":true}
//   {"id":8,"cmd":"subscribe","signals":["aircraft.alt_ft"],"rate_hz":10}
//   {"id":9,"cmd":"unsubscribe"}
//   {"id":10,"cmd":"describe"}    the flight: title, signals, tunable parameters
//   {"cmd":"auth","token":"..."}    first line on a non-loopback listener
// Replies: {"id":1,"ok":true} or {"id":1,"ok":false,"error":"..."}; a line
// that is not JSON or not a request gets an error reply (id null when it
// could not be read) and never stops anything.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/command_queue.h"

namespace pheagle::net {

// Splits a byte stream into lines of at most max_line_bytes (not counting
// the '\n'). A longer line is reported once as oversized and skipped up to
// its '\n'. Storage is reserved once; feeding allocates nothing.
class LineFramer {
 public:
  explicit LineFramer(std::size_t max_line_bytes = 4096);

  enum class Event { line, oversized };
  // Calls sink(Event, std::string_view line) for each complete line (the
  // view is valid during the call only).
  template <typename Sink>
  void feed(std::string_view bytes, Sink&& sink);

  std::uint64_t oversized_count() const { return oversized_; }

 private:
  std::string line_;
  std::size_t max_;
  bool skipping_ = false;
  std::uint64_t oversized_ = 0;
};

enum class InstructorCommand {
  pause, resume, toggle_pause, reset, reset_params, stop, record_start, record_stop,
  snapshot, restore, set_param, reposition, time_scale, flight, forces_off, subscribe, unsubscribe, auth, describe
};
const char* to_string(InstructorCommand c);

struct InstructorRequest {
  std::optional<std::int64_t> id;
  InstructorCommand command = InstructorCommand::pause;
  int slot = 0;                                    // snapshot, restore
  std::string block, param;                        // set_param
  std::vector<double> values;                      // set_param (1..16)
  std::optional<double> alt_ft, vt_fps, heading_deg;  // reposition
  double scale = 1;                                // time_scale
  std::string name;                                // flight
  bool on = false;                                 // forces_off
  std::vector<std::string> signals;                // subscribe
  double rate_hz = 0;                              // subscribe
  std::string token;                               // auth
};

struct InstructorParse {
  std::optional<InstructorRequest> request;  // set when the line is a valid request
  std::optional<std::int64_t> id;            // the id, when it could be read
  std::string error;                         // why not, for the error reply
};

inline constexpr int kMaxSnapshotSlot = 9;
inline constexpr std::size_t kMaxSetValues = 16;
inline constexpr std::size_t kMaxSubscribedSignals = 64;
inline constexpr double kMaxSubscribeRateHz = 1000;

InstructorParse parse_instructor_line(std::string_view line);

std::string ok_reply(std::optional<std::int64_t> id);
std::string error_reply(std::optional<std::int64_t> id, std::string_view message);

// A queue command as the request line that asks a remote flight for it
// (what `pheagle instructor` sends for the panel's buttons); "" for
// kRecordToggle, which the protocol leaves to the sender (record_start or
// record_stop), and for a set_param that does not fit (num_values < 0).
std::string encode_command(const Command& c, std::optional<std::int64_t> id = std::nullopt);

// Equal strings, in a time that depends only on the lengths, not on where
// they first differ (a token compare must not leak a prefix match).
bool constant_time_equal(std::string_view a, std::string_view b);

// ---------------------------------------------------------------------------
template <typename Sink>
void LineFramer::feed(std::string_view bytes, Sink&& sink) {
  for (char c : bytes) {
    if (c == '\n') {
      if (skipping_) {
        skipping_ = false;
      } else {
        std::string_view l = line_;
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        sink(Event::line, l);
      }
      line_.clear();
      continue;
    }
    if (skipping_) continue;
    if (line_.size() == max_) {
      skipping_ = true;
      ++oversized_;
      sink(Event::oversized, std::string_view(line_));
      line_.clear();
      continue;
    }
    line_.push_back(c);
  }
}

}  // namespace pheagle::net
