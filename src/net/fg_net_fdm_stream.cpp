#include "net/fg_net_fdm_stream.h"

#include <limits>

namespace pheagle::net {

FgNetFdmDecode FgNetFdmStreamFilter::offer(std::span<const std::byte> datagram, double now_s) {
  const FgNetFdmDecode d = decode_fg_net_fdm(datagram, version_, newest_);
  switch (d) {
    case FgNetFdmDecode::ok:
      ++counts_.accepted;
      newest_s_ = now_s;
      break;
    case FgNetFdmDecode::wrong_size: ++counts_.wrong_size; break;
    case FgNetFdmDecode::wrong_version: ++counts_.wrong_version; break;
    case FgNetFdmDecode::bad_count: ++counts_.bad_count; break;
  }
  return d;
}

double FgNetFdmStreamFilter::silence_s(double now_s) const {
  return has_data() ? now_s - newest_s_ : std::numeric_limits<double>::infinity();
}

}  // namespace pheagle::net
