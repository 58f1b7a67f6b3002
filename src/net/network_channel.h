#pragma once
// What a publishing block (visual_out, flightgear_out, dis) sends through:
// the per-run half of the block. The block is immutable and shared by every
// context of the diagram (trim, snapshots, batch runs); the socket, the
// sequence number and the DIS send policy belong to one run, so the program
// flying the diagram opens one channel per block and binds it to the run's
// "network_channel" host binding (net/network_channels.h). An unbound block
// (a scratch context, `pheagle help`) sends nothing.
//
// publish() is called once a step, on the sim thread, after the step's
// outputs are known: it encodes into a buffer laid out when the channel
// opened and hands it to a non-blocking socket. It allocates nothing and
// never waits (a send that would block is dropped and counted).
#include <cstdint>

#include "sim/vehicle_snapshot.h"

namespace pheagle::net {

struct ChannelCounts {
  std::uint64_t published = 0;  // datagrams handed to the socket
  std::uint64_t dropped = 0;    // the socket refused them (would block, error)
};

class NetworkChannel {
 public:
  virtual ~NetworkChannel() = default;
  // The vehicle at sim time s.time_s; returns how many datagrams went out.
  virtual int publish(const VehicleSnapshot& s) = 0;
  virtual const ChannelCounts& counts() const = 0;
  // "visual_out to 127.0.0.1:5700", for logs.
  virtual const char* describe() const = 0;
};

}  // namespace pheagle::net
