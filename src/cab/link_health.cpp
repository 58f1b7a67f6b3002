#include "cab/link_health.h"

namespace pheagle::cab {

LinkHealth::Verdict LinkHealth::judge(DecodeResult decoded, const NodeDatagram& d, double now_s) {
  ++counters_.received;
  if (decoded != DecodeResult::ok) {
    ++counters_.malformed;
    return Verdict::malformed;
  }
  // After a silence the peer may have restarted its count: start afresh.
  if (heard_ && !silent(now_s)) {
    if (d.sequence == last_sequence_) {
      ++counters_.duplicate;
      return Verdict::duplicate;
    }
    if (d.sequence < last_sequence_) {
      ++counters_.stale;
      return Verdict::stale;
    }
  }
  heard_ = true;
  was_silent_ = false;
  last_heard_s_ = now_s;
  last_sequence_ = d.sequence;
  ++(d.heartbeat ? counters_.heartbeats : counters_.applied);
  return Verdict::accept;
}

bool LinkHealth::silent(double now_s) {
  const bool silent_now = !heard_ || now_s - last_heard_s_ > timeout_s_;
  if (silent_now && !was_silent_) ++counters_.timeouts;
  was_silent_ = silent_now;
  return silent_now;
}

}  // namespace pheagle::cab
