#include "cab/io_node.h"

namespace pheagle::cab {

IoNode::IoNode(const CabDefinition& cab, CabCards& cards, const std::string& listen, double timeout_s)
    : cab_(cab), cards_(cards), socket_(listen), health_(timeout_s) {
  zero_forces();
}

void IoNode::poll(double now_s) {
  bool accepted = false;
  bool have_values = false;
  while (auto n = socket_.receive(rx_, from_)) {
    const DecodeResult r = decode(std::span<const std::uint8_t>(rx_.data(), *n), DatagramKind::outputs,
                                  node_max_values, in_);
    if (health_.judge(r, in_, now_s) != LinkHealth::Verdict::accept) continue;
    accepted = true;
    peer_ = from_;
    have_peer_ = true;
    if (!in_.heartbeat) {
      newest_ = in_;
      have_values = true;
    }
  }
  if (have_values) apply(newest_);
  sim_silent_ = health_.silent(now_s);
  if (sim_silent_) zero_forces();
  if (accepted) reply();
}

void IoNode::apply(const NodeDatagram& outputs) {
  for (const DaChannel& ch : cab_.da_channels) {
    DaConverter& card = cards_.da(ch.card);
    if (ch.channel < card.channel_count()) card.write(ch.channel, outputs.values[da_slot(ch)]);
  }
}

void IoNode::zero_forces() {
  for (const DaChannel& ch : cab_.da_channels) {
    DaConverter& card = cards_.da(ch.card);
    if (ch.role == DaRole::force && ch.channel < card.channel_count()) card.write(ch.channel, 0.0);
  }
}

void IoNode::reply() {
  AdConverter& ad = cards_.ad();
  out_.kind = DatagramKind::inputs;
  out_.heartbeat = false;
  out_.sequence = ++sequence_;
  out_.echo = health_.last_sequence();
  out_.count = max_ad_channels;
  out_.values.fill(0.0);
  for (int ch = 0; ch < ad.channel_count() && ch < max_ad_channels; ++ch)
    out_.values[static_cast<std::size_t>(ch)] = ad.read(ch).volts_V;
  out_.faults = static_cast<std::uint32_t>(ad.fault_count());
  const std::size_t n = encode(out_, tx_);
  if (!socket_.send(std::span<const std::uint8_t>(tx_.data(), n), peer_)) ++health_.counters().send_failures;
}

}  // namespace pheagle::cab
