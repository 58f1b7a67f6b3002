#pragma once
// The instructor station over TCP (issue 16 item 4): a server on its own
// thread that speaks the line-delimited JSON of net/instructor_protocol.h,
// turns requests into Commands for the flight's queue (sim/command_queue.h)
// and streams subscribed signals from the flight's SignalMirror.
//
// The sim thread never waits on it: the loop only drains the command queue
// between steps and publishes its mirror after each tick (both lock-free for
// the sim thread, neither allocates). Everything else (sockets, JSON,
// timers, per-client buffers) lives on the server's thread.
//
// Security: it binds where it is told; an address that is not a loopback
// address needs a token (the server refuses to start without one), and a
// client must then send {"cmd":"auth","token":...} as its first line.
// Tokens are compared in constant time; a wrong one, or any other first
// line, gets an error reply, the connection is closed and the refusal is
// logged with the peer's address.
//
// Robustness: a line that is not JSON, not a request, or longer than 4096
// bytes gets an error reply and the connection goes on. A client that does
// not read what it is sent (its unsent replies and stream lines exceed
// max_pending_bytes, or a write makes no progress for max_write_stall_s) is
// dropped and logged: the server never queues without bound and never
// blocks.
//
// Usage (the flight loop's owner):
//   InstructorServer server({.listen = "127.0.0.1:5800"}, session.commands());
//   auto mirror = std::make_shared<SignalMirror>(sim.context().signals.size());
//   session.set_mirror(mirror.get());
//   server.set_flight({sim.shared_diagram(), mirror, "Navion at 5000 ft"});
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "sim/command_queue.h"
#include "sim/diagram.h"
#include "sim/signal_mirror.h"

namespace pheagle::net {

struct InstructorServerOptions {
  std::string listen = "127.0.0.1:0";  // HOST:PORT; port 0 = any free port
  std::string token;                   // required when `listen` is not loopback
  std::size_t max_pending_bytes = 256 * 1024;  // per client, unsent
  double max_write_stall_s = 2;        // a write with no progress this long drops the client
  int snapshot_slots = 4;              // FlightSession::kSnapshotSlots
  double min_time_scale = 0.1, max_time_scale = 10;  // what FlightSession accepts
  // Choose the next flight by name (the catalog's scenario stem): "" when
  // accepted, else why not. Empty = this sim flies one scenario only.
  std::function<std::string(std::string_view name)> choose_flight;
};

// The flight now flying, as the server needs it (replaced between flights).
struct InstructorFlight {
  std::shared_ptr<const Diagram> diagram;
  std::shared_ptr<SignalMirror> mirror;  // published by the flight loop
  std::string title;
};

struct InstructorCounts {
  std::uint64_t connections = 0, refused = 0, dropped_slow = 0;
  std::uint64_t requests = 0, errors = 0, oversized = 0, stream_lines = 0;
};

class InstructorServer {
 public:
  // Binds and starts its thread. Throws InputError when `listen` is not an
  // address, when it is not loopback and no token is given, or when the
  // port cannot be bound.
  InstructorServer(InstructorServerOptions options, CommandQueue& commands);
  ~InstructorServer();  // closes every connection and joins the thread
  InstructorServer(const InstructorServer&) = delete;
  InstructorServer& operator=(const InstructorServer&) = delete;

  // Any thread. Subscriptions are resolved again against the new flight
  // (a name it lacks ends that subscription, and the client is told).
  void set_flight(InstructorFlight flight);
  std::uint16_t port() const;
  std::string address() const;  // "HOST:PORT" as bound
  InstructorCounts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether clients on `listen` (HOST:PORT) must authenticate: every address
// but a loopback one (127.0.0.0/8, ::1, a name resolving there).
bool instructor_needs_token(std::string_view listen);

// The token the operator wrote in `file` (surrounding whitespace removed).
// InputError when the file cannot be read or holds no token; a warning when
// other users may read it.
std::string read_instructor_token(const std::filesystem::path& file);

}  // namespace pheagle::net
