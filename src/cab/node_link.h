#pragma once
// The sim side of the I/O node link (`[cab] node = "host:port"`): once a
// step, send the D/A volts and take the newest A/D volts the node sent.
//   poll_inputs(): reads every waiting inputs datagram; the newest valid one
//     is scaled like a local scan (CabInputScaler: calibration, negation,
//     smoothing); malformed, stale and duplicated ones are dropped, counted.
//   send_outputs(): one outputs datagram (or a heartbeat: alive, nothing to
//     apply, for a paused sim).
// Silence of the node for more than the timeout raises fault() and holds
// the last inceptor values. The round trip of each reply is measured from
// the echo of the sequence it answers. Nothing here allocates.
#include <array>
#include <string>

#include "cab/cab_definition.h"
#include "cab/cab_scaling.h"
#include "cab/link_health.h"
#include "cab/node_datagram.h"
#include "cab/udp_endpoint.h"

namespace pheagle::cab {

class NodeLink {
 public:
  NodeLink(const CabDefinition& cab, const std::string& node, double dt_s, double timeout_s = 0.050,
           const std::string& local = "0.0.0.0:0");

  void send_outputs(const DaValues& da_V, double now_s);  // da_V by da_channels index
  void send_heartbeat(double now_s);
  int poll_inputs(double now_s);  // number of datagrams applied
  // For tests and benchmarks only: sleeps until an answer waits or the time passes.
  bool wait(double timeout_s) { return socket_.wait_readable(timeout_s); }

  const AdValues& values() const { return scaler_.values(); }  // by ad_channels index
  const AdValues& volts() const { return volts_; }             // by ad_channels index
  bool fault() const { return fault_; }
  std::uint32_t node_ad_faults() const { return node_faults_; }
  double last_round_trip_s() const { return last_rtt_s_; }
  // The last sequence sent, and the last one the node's answers echoed.
  std::uint32_t sequence() const { return sequence_; }
  std::uint32_t answered() const { return answered_; }
  const LinkCounters& counters() const { return health_.counters(); }

 private:
  void send(double now_s);

  const CabDefinition& cab_;
  UdpEndpoint socket_;
  asio::ip::udp::endpoint node_;
  asio::ip::udp::endpoint from_;
  LinkHealth health_;
  CabInputScaler scaler_;
  bool fault_ = true;
  std::uint32_t sequence_ = 0;
  std::uint32_t node_faults_ = 0;
  double last_rtt_s_ = 0.0;
  std::uint32_t answered_ = 0;
  std::array<double, 256> sent_at_s_{};  // by sequence % 256, for the round trip
  AdValues volts_{};
  std::array<bool, max_ad_channels> fresh_{};
  std::array<std::uint8_t, node_max_bytes> rx_{};
  std::array<std::uint8_t, node_max_bytes> tx_{};
  NodeDatagram in_;
  NodeDatagram out_;
};

}  // namespace pheagle::cab
