#pragma once
// The other entities on a DIS exercise, as a receiver sees them: a fixed
// table (no allocation after construction) of the last Entity State PDU of
// each entity, dead-reckoned to any time between PDUs.
//
// Offered datagrams are dropped and counted when malformed (any DisDecode
// other than ok, apart from other PDU types, counted separately: a DIS
// network carries many), from another exercise, our own entity (our PDUs
// come back to us on broadcast and multicast), or when the table is full.
// An entity silent for longer than its timeout (IEEE 1278.1: 2.4 heartbeats,
// 12 s) is dropped from the table by expire().
#include <array>
#include <cstdint>
#include <span>

#include "net/dead_reckoning.h"
#include "net/dis_entity_state.h"

namespace pheagle::net {

struct DisEntityCounts {
  std::uint64_t accepted = 0, malformed = 0, other_pdu_types = 0, other_exercise = 0, own = 0,
                table_full = 0, timed_out = 0;
};

class DisEntityTable {
 public:
  static constexpr std::size_t kCapacity = 64;

  struct Entry {
    bool in_use = false;
    EntityStatePdu last;
    DeadReckoningModel model;
    double received_s = 0;
  };

  DisEntityTable(std::uint8_t exercise_id, DisEntityId own_id, double timeout_s = 12.0)
      : exercise_id_(exercise_id), own_(own_id), timeout_s_(timeout_s) {}

  void offer(std::span<const std::byte> datagram, double now_s);
  void expire(double now_s);

  std::size_t size() const;
  const std::array<Entry, kCapacity>& entries() const { return entries_; }
  const Entry* find(const DisEntityId& id) const;
  const DisEntityCounts& counts() const { return counts_; }

 private:
  std::uint8_t exercise_id_;
  DisEntityId own_;
  double timeout_s_;
  std::array<Entry, kCapacity> entries_{};
  DisEntityCounts counts_;
};

}  // namespace pheagle::net
