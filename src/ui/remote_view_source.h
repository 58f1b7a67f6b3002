#pragma once
// What `pheagle view --listen` draws: the vehicle state received on a UDP
// port, as a PhEagle visual channel (PHEV v1) or FlightGear/JSBSim native FDM
// output (FGNetFDM v24 or v25), every packet checked for exact size and
// version. poll() drains the socket (every queued datagram; the newest
// wins), and at(now) gives the state to draw at the view's own frame time:
// interpolated between the last two accepted datagrams, extrapolated at most
// one step past the newest (net/view_interpolation.h). After 1 s without an
// accepted datagram the view has no data and says so.
//
// Late, duplicated and malformed datagrams are dropped and counted
// (net/visual_stream.h; FGNetFDM has no sequence number: wrong size or
// version are counted, the last one read wins, as in FlightGear).
#include <cstdint>
#include <string>

#include "net/fg_net_fdm_stream.h"
#include "net/geodesy.h"
#include "net/udp.h"
#include "net/visual_stream.h"

namespace pheagle {

enum class RemoteFormat { phev, fgnetfdm24, fgnetfdm25 };
// "phev" | "fgnetfdm24" | "fgnetfdm25"; InputError otherwise.
RemoteFormat parse_remote_format(const std::string& text);

struct RemoteViewFrame {
  VehicleSnapshot state;
  bool has_data = false;  // something was accepted, and not more than 1 s ago
  double silence_s = 0;   // since the last accepted datagram (infinity before the first)
};

struct RemoteViewCounts {
  std::uint64_t accepted = 0, late = 0, duplicate = 0, malformed = 0;
};

class RemoteViewSource {
 public:
  static constexpr double kNoDataAfter_s = 1.0;

  // listen: "HOST:PORT" (":5700" any interface, a multicast group to join);
  // origin: the flat earth FGNetFDM's geodetic position is taken about.
  RemoteViewSource(const std::string& listen, RemoteFormat format, const net::FlatEarthOrigin& origin);

  // Drains the socket; `on_accepted(state)` for each accepted datagram, in
  // order (an off-screen run records exactly these). Returns how many arrived.
  template <typename F>
  int poll(double now_s, F&& on_accepted) {
    int n = 0;
    while (auto d = rx_.poll()) {
      ++n;
      if (offer(*d, now_s)) on_accepted(newest_);
    }
    return n;
  }
  int poll(double now_s) {
    return poll(now_s, [](const VehicleSnapshot&) {});
  }
  RemoteViewFrame at(double now_s) const;
  RemoteViewCounts counts() const;
  std::uint16_t port() const { return rx_.port(); }

 private:
  bool offer(std::span<const std::byte> d, double now_s);

  net::UdpReceiver rx_;
  RemoteFormat format_;
  net::FlatEarthOrigin origin_;
  net::VisualStreamFilter visual_;
  net::FgNetFdmStreamFilter fdm_;
  VehicleSnapshot newest_, previous_;
  bool has_previous_ = false;
  double newest_arrival_s_ = -1;
};

}  // namespace pheagle
