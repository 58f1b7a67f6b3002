#pragma once
// A view fed by FlightGear or JSBSim's native FDM output: every datagram is
// offered; one of exactly the configured version's size and version number
// replaces the last (FGNetFDM has no sequence number: as in FlightGear, the
// last one read wins). Everything else is dropped and counted by reason.
#include <cstdint>
#include <span>

#include "net/fg_net_fdm.h"

namespace pheagle::net {

struct FgNetFdmCounts {
  std::uint64_t accepted = 0, wrong_size = 0, wrong_version = 0, bad_count = 0;
};

class FgNetFdmStreamFilter {
 public:
  explicit FgNetFdmStreamFilter(FgNetFdmVersion version) : version_(version) {}

  FgNetFdmDecode offer(std::span<const std::byte> datagram, double now_s);

  bool has_data() const { return counts_.accepted > 0; }
  const FgNetFdm& newest() const { return newest_; }
  double newest_time_s() const { return newest_s_; }  // receiver clock at arrival
  const FgNetFdmCounts& counts() const { return counts_; }
  double silence_s(double now_s) const;

 private:
  FgNetFdmVersion version_;
  FgNetFdm newest_;
  double newest_s_ = 0;
  FgNetFdmCounts counts_;
};

}  // namespace pheagle::net
