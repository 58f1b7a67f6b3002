#pragma once
// One datagram to a channel's socket, counted as published or dropped (a
// send that would block, or an error): the last line of every channel.
#include <span>

#include "net/network_channel.h"
#include "net/udp.h"

namespace pheagle::net {

inline int send_counted(UdpSender& tx, std::span<const std::byte> datagram, ChannelCounts& counts) {
  const bool sent = tx.send(datagram);
  ++(sent ? counts.published : counts.dropped);
  return sent ? 1 : 0;
}

}  // namespace pheagle::net
