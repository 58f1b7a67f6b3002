#include "net/dis_entity_table.h"

namespace pheagle::net {

void DisEntityTable::offer(std::span<const std::byte> datagram, double now_s) {
  EntityStatePdu p;
  const DisDecode d = decode_entity_state(datagram, p);
  if (d == DisDecode::not_entity_state) {
    ++counts_.other_pdu_types;
    return;
  }
  if (d != DisDecode::ok) {
    ++counts_.malformed;
    return;
  }
  if (p.exercise_id != exercise_id_) {
    ++counts_.other_exercise;
    return;
  }
  if (p.entity_id == own_) {
    ++counts_.own;
    return;
  }
  Entry* slot = nullptr;
  for (Entry& e : entries_) {
    if (e.in_use && e.last.entity_id == p.entity_id) {
      slot = &e;
      break;
    }
    if (!e.in_use && !slot) slot = &e;
  }
  if (!slot) {
    ++counts_.table_full;
    return;
  }
  // The receiver's clock, not the sender's timestamp: the two hosts' clocks
  // need not agree, and relative timestamps say nothing across hosts.
  *slot = {true, p, dead_reckoning_model(p, now_s), now_s};
  ++counts_.accepted;
}

void DisEntityTable::expire(double now_s) {
  for (Entry& e : entries_)
    if (e.in_use && now_s - e.received_s > timeout_s_) {
      e.in_use = false;
      ++counts_.timed_out;
    }
}

std::size_t DisEntityTable::size() const {
  std::size_t n = 0;
  for (const Entry& e : entries_) n += e.in_use ? 1 : 0;
  return n;
}

const DisEntityTable::Entry* DisEntityTable::find(const DisEntityId& id) const {
  for (const Entry& e : entries_)
    if (e.in_use && e.last.entity_id == id) return &e;
  return nullptr;
}

}  // namespace pheagle::net
