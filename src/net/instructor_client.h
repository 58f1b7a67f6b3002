#pragma once
// The instructor station's end of the protocol (net/instructor_protocol.h):
// `pheagle instructor --connect HOST:PORT` draws the fly window's panel
// against this client instead of the local queue. It is a CommandSink, so a
// panel button becomes the request line for the same command; a thread of
// its own reads replies and the subscription stream, and keeps the newest
// stream line for the window to draw.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/command_queue.h"
#include "sim/signal_mirror.h"

namespace pheagle::net {

struct RemoteParam {
  std::string block, param, unit, doc;
  std::vector<double> values;
};

// What `describe` tells of the flight.
struct RemoteFlight {
  std::string title;
  std::vector<RemoteParam> params;
  std::vector<std::string> signals;
};

// The newest stream line.
struct RemoteState {
  std::uint64_t lines = 0;  // stream lines received (0 = none yet)
  MirrorStatus status;
  std::map<std::string, std::vector<double>> values;
  std::string last_error;  // the newest error reply or event error ("" = none)
  std::string last_event;  // the newest event line (a new flight), as text
};

class InstructorClient : public CommandSink {
 public:
  // Connects (InputError for an address that is not HOST:PORT,
  // runtime_error when nobody answers) and, with a token, authenticates
  // (runtime_error when refused).
  InstructorClient(const std::string& host_port, const std::string& token = "");
  ~InstructorClient() override;
  InstructorClient(const InstructorClient&) = delete;
  InstructorClient& operator=(const InstructorClient&) = delete;

  bool push(const Command& c) override;  // false when the line could not be sent
  // Waits for the reply (runtime_error after timeout_s or on an error reply).
  RemoteFlight describe(double timeout_s = 3);
  void subscribe(const std::vector<std::string>& signals, double rate_hz);
  void choose_flight(const std::string& name);
  RemoteState state() const;
  bool connected() const { return !closed_.load(); }

 private:
  bool send_line(const std::string& line);
  std::string request(const std::string& line_without_id, double timeout_s);  // the reply's text
  void read_loop();
  void on_line(const std::string& line);

  int fd_ = -1;
  std::thread reader_;
  std::atomic<bool> stop_{false}, closed_{false};
  std::mutex send_mu_;
  mutable std::mutex mu_;
  RemoteState state_;
  std::int64_t next_id_ = 1000;
  std::map<std::int64_t, std::string> replies_;  // by id, until taken
};

}  // namespace pheagle::net
