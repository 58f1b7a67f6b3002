#include "cab/node_link.h"

#include "cab/io_node.h"

namespace pheagle::cab {

NodeLink::NodeLink(const CabDefinition& cab, const std::string& node, double dt_s, double timeout_s,
                   const std::string& local)
    : cab_(cab), socket_(local), node_(parse_endpoint(socket_.context(), node)), health_(timeout_s),
      scaler_(cab, dt_s) {}

void NodeLink::send_outputs(const DaValues& da_V, double now_s) {
  out_.heartbeat = false;
  out_.count = node_max_values;
  out_.values.fill(0.0);
  for (std::size_t i = 0; i < cab_.da_channels.size(); ++i) out_.values[da_slot(cab_.da_channels[i])] = da_V[i];
  send(now_s);
}

void NodeLink::send_heartbeat(double now_s) {
  out_.heartbeat = true;
  send(now_s);
}

void NodeLink::send(double now_s) {
  out_.kind = DatagramKind::outputs;
  out_.sequence = ++sequence_;
  out_.echo = health_.last_sequence();
  out_.faults = 0;
  sent_at_s_[out_.sequence % sent_at_s_.size()] = now_s;
  const std::size_t n = encode(out_, tx_);
  if (!socket_.send(std::span<const std::uint8_t>(tx_.data(), n), node_)) ++health_.counters().send_failures;
}

int NodeLink::poll_inputs(double now_s) {
  int applied = 0;
  bool have_values = false;
  while (auto n = socket_.receive(rx_, from_)) {
    const DecodeResult r = decode(std::span<const std::uint8_t>(rx_.data(), *n), DatagramKind::inputs,
                                  max_ad_channels, in_);
    if (health_.judge(r, in_, now_s) != LinkHealth::Verdict::accept) continue;
    if (in_.echo != 0 && sequence_ - in_.echo < sent_at_s_.size()) {
      last_rtt_s_ = now_s - sent_at_s_[in_.echo % sent_at_s_.size()];
      answered_ = in_.echo;
    }
    if (in_.heartbeat) continue;
    node_faults_ = in_.faults;
    for (std::size_t i = 0; i < cab_.ad_channels.size(); ++i)
      volts_[i] = in_.values[static_cast<std::size_t>(cab_.ad_channels[i].channel)];
    have_values = true;
    ++applied;
  }
  fault_ = health_.silent(now_s);
  if (have_values) {
    fresh_.fill(true);
    scaler_.update(volts_, fresh_);
  }
  return applied;
}

}  // namespace pheagle::cab
