#include "ui/remote_view_source.h"

#include <limits>

#include "net/vehicle_conversions.h"
#include "net/view_interpolation.h"
#include "sim/input_error.h"

namespace pheagle {

RemoteFormat parse_remote_format(const std::string& text) {
  if (text == "phev") return RemoteFormat::phev;
  if (text == "fgnetfdm24") return RemoteFormat::fgnetfdm24;
  if (text == "fgnetfdm25") return RemoteFormat::fgnetfdm25;
  throw InputError(SourcePlace{}, "--format", "phev, fgnetfdm24 or fgnetfdm25", "\"" + text + "\"");
}

RemoteViewSource::RemoteViewSource(const std::string& listen, RemoteFormat format, const net::FlatEarthOrigin& origin)
    : rx_(listen), format_(format), origin_(origin),
      fdm_(format == RemoteFormat::fgnetfdm25 ? net::FgNetFdmVersion::v25 : net::FgNetFdmVersion::v24) {}

bool RemoteViewSource::offer(std::span<const std::byte> d, double now_s) {
  if (format_ == RemoteFormat::phev) {
    if (visual_.offer(d, now_s) != net::VisualStreamFilter::Verdict::accepted) return false;
    previous_ = newest_;
    has_previous_ = newest_arrival_s_ >= 0;
    newest_ = visual_.newest().state;
  } else {
    if (fdm_.offer(d, now_s) != net::FgNetFdmDecode::ok) return false;
    previous_ = newest_;
    has_previous_ = newest_arrival_s_ >= 0;
    newest_ = net::vehicle_from_fg_net_fdm(origin_, fdm_.newest());
    // Sim time for interpolation: the receiver's clock at arrival.
    newest_.time_s = now_s;
  }
  newest_arrival_s_ = now_s;
  return true;
}

RemoteViewFrame RemoteViewSource::at(double now_s) const {
  RemoteViewFrame f;
  if (newest_arrival_s_ < 0) {
    f.silence_s = std::numeric_limits<double>::infinity();
    return f;
  }
  f.silence_s = now_s - newest_arrival_s_;
  f.has_data = f.silence_s <= kNoDataAfter_s;
  // The sender's time now, estimated from the newest datagram's arrival.
  const double display_time_s = newest_.time_s + f.silence_s;
  f.state = has_previous_ ? net::state_at_display_time(previous_, newest_, display_time_s).state : newest_;
  return f;
}

RemoteViewCounts RemoteViewSource::counts() const {
  if (format_ == RemoteFormat::phev) {
    const auto& c = visual_.counts();
    return {c.accepted, c.late, c.duplicate, c.malformed};
  }
  const auto& c = fdm_.counts();
  return {c.accepted, 0, 0, c.wrong_size + c.wrong_version + c.bad_count};
}

}  // namespace pheagle
