#pragma once
// The node side of the I/O node (`pheagle io-node`): the cards of the cab
// run on the I/O computer, as in the lab, and the sim drives them over UDP.
// poll(), called in the node's loop:
//   1. reads every waiting datagram; the newest valid outputs datagram sets
//      every D/A channel (malformed, stale and duplicated ones are dropped
//      and counted, never applied);
//   2. while the sim has been silent for more than the timeout (50 ms by
//      default, and before it has ever spoken) the gauges hold their last
//      voltage and every force channel is written 0 V, on every poll;
//   3. after any accepted datagram (values or heartbeat), scans the A/D card
//      and replies with an inputs datagram (ad0_V .. ad15_V) to the sender.
// A sim killed mid-flight therefore leaves the forces on for at most the
// timeout plus one poll period. Nothing in poll() allocates.
#include <array>
#include <string>

#include "cab/cab_cards.h"
#include "cab/cab_definition.h"
#include "cab/link_health.h"
#include "cab/node_datagram.h"
#include "cab/udp_endpoint.h"

namespace pheagle::cab {

inline constexpr double default_link_timeout_s = 0.050;

class IoNode {
 public:
  IoNode(const CabDefinition& cab, CabCards& cards, const std::string& listen,
         double timeout_s = default_link_timeout_s);

  void poll(double now_s);
  // For the node's loop: sleeps until a datagram waits or `timeout_s` passes.
  bool wait(double timeout_s) { return socket_.wait_readable(timeout_s); }

  bool sim_silent() const { return sim_silent_; }
  const LinkCounters& counters() const { return health_.counters(); }
  std::uint16_t port() const { return socket_.local_port(); }

 private:
  void apply(const NodeDatagram& outputs);
  void zero_forces();
  void reply();

  const CabDefinition& cab_;
  CabCards& cards_;
  UdpEndpoint socket_;
  LinkHealth health_;
  bool sim_silent_ = true;
  bool have_peer_ = false;
  asio::ip::udp::endpoint peer_;
  asio::ip::udp::endpoint from_;
  std::uint32_t sequence_ = 0;
  std::array<std::uint8_t, node_max_bytes> rx_{};
  std::array<std::uint8_t, node_max_bytes> tx_{};
  NodeDatagram in_;
  NodeDatagram newest_;
  NodeDatagram out_;
};

// The 32 D/A slots of an outputs datagram: card x 16 + channel.
inline std::size_t da_slot(const DaChannel& ch) { return static_cast<std::size_t>(ch.card * 16 + ch.channel); }

}  // namespace pheagle::cab
