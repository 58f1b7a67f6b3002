#include "net/visual_stream.h"

#include <limits>

namespace pheagle::net {

VisualStreamFilter::Verdict VisualStreamFilter::offer(std::span<const std::byte> datagram, double now_s) {
  VisualDatagram d;
  if (decode_visual(datagram, d) != VisualDecode::ok) {
    ++counts_.malformed;
    return Verdict::malformed;
  }
  if (newest_) {
    const auto ahead = static_cast<std::int32_t>(d.sequence - newest_->sequence);
    const std::uint32_t behind = newest_->sequence - d.sequence;
    if (ahead == 0) {
      ++counts_.duplicate;
      return Verdict::duplicate;
    }
    if (ahead < 0 && behind <= kRestartWindow) {
      ++counts_.late;
      return Verdict::late;
    }
    if (ahead > 0) {
      counts_.skipped += static_cast<std::uint32_t>(ahead) - 1;
    } else {
      ++counts_.restarts;
    }
  }
  previous_ = newest_;
  newest_ = d;
  last_accepted_s_ = now_s;
  ++counts_.accepted;
  return Verdict::accepted;
}

double VisualStreamFilter::silence_s(double now_s) const {
  if (!newest_) return std::numeric_limits<double>::infinity();
  return now_s - last_accepted_s_;
}

}  // namespace pheagle::net
