#pragma once
// What both ends of the I/O node link keep about the datagrams they receive:
// which to apply (sequence numbers strictly increasing; after a silence any
// sequence starts afresh, so a restarted peer is picked up), when the peer
// fell silent, and counters of everything dropped. Sequence numbers are
// 32 bits: at 1 kHz they wrap after 49 days, beyond any session.
#include <cstdint>

#include "cab/node_datagram.h"

namespace pheagle::cab {

struct LinkCounters {
  std::uint64_t received = 0;    // datagrams read from the socket
  std::uint64_t applied = 0;     // value datagrams applied
  std::uint64_t heartbeats = 0;  // heartbeats accepted
  std::uint64_t malformed = 0;   // failed decode(): never applied
  std::uint64_t duplicate = 0;   // sequence equal to the last accepted
  std::uint64_t stale = 0;       // sequence older than the last accepted (reordered)
  std::uint64_t timeouts = 0;    // times the peer fell silent
  std::uint64_t send_failures = 0;
};

class LinkHealth {
 public:
  explicit LinkHealth(double timeout_s) : timeout_s_(timeout_s) {}

  enum class Verdict { accept, malformed, duplicate, stale };
  // Classifies one received datagram and counts it; `now_s` on a monotonic clock.
  Verdict judge(DecodeResult decoded, const NodeDatagram& d, double now_s);
  // True while the peer has said nothing valid for more than the timeout
  // (and before it ever has). Counts the moment it falls silent.
  bool silent(double now_s);

  const LinkCounters& counters() const { return counters_; }
  LinkCounters& counters() { return counters_; }
  double timeout_s() const { return timeout_s_; }
  std::uint32_t last_sequence() const { return last_sequence_; }

 private:
  double timeout_s_;
  bool heard_ = false;
  bool was_silent_ = true;
  double last_heard_s_ = 0.0;
  std::uint32_t last_sequence_ = 0;
  LinkCounters counters_;
};

}  // namespace pheagle::cab
