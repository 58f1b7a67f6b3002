#pragma once
// The receiving end of a visual channel, without the socket: every datagram
// that arrives is offered here; only a well-formed one newer than the newest
// kept so far is applied. Late (reordered), duplicated and malformed
// datagrams are dropped and counted, never applied. Keeps the last two
// accepted states for interpolation (view_interpolation.h) and the time of
// the last one for the "no data" timer.
//
// Sequence numbers wrap at 2^32 and are compared as serial numbers (RFC
// 1982): b is newer than a when (int32)(b - a) > 0. A datagram more than
// kRestartWindow behind the newest is taken as a sender that restarted (its
// count began again at 0), not as a late one: it is accepted and counted.
#include <cstdint>
#include <optional>
#include <span>

#include "net/visual_datagram.h"

namespace pheagle::net {

struct StreamCounts {
  std::uint64_t accepted = 0, late = 0, duplicate = 0, malformed = 0, restarts = 0;
  // Sequence numbers jumped over when a newer one arrived (loss, or
  // reordering: one that turns up later is also counted as late).
  std::uint64_t skipped = 0;
};

class VisualStreamFilter {
 public:
  static constexpr std::uint32_t kRestartWindow = 1024;

  enum class Verdict { accepted, late, duplicate, malformed };
  // now_s: the receiver's clock when the datagram arrived.
  Verdict offer(std::span<const std::byte> datagram, double now_s);

  bool has_data() const { return newest_.has_value(); }
  const VisualDatagram& newest() const { return *newest_; }            // requires has_data()
  const std::optional<VisualDatagram>& previous() const { return previous_; }
  const StreamCounts& counts() const { return counts_; }

  // Seconds since the last accepted datagram (infinity before the first).
  double silence_s(double now_s) const;
  bool silent(double now_s, double timeout_s = 1.0) const { return silence_s(now_s) > timeout_s; }

 private:
  std::optional<VisualDatagram> newest_, previous_;
  double last_accepted_s_ = 0;
  StreamCounts counts_;
};

}  // namespace pheagle::net
