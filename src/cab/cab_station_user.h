#pragma once
// What a block bound to the cab station (host binding "cab_station") tells
// the program that opens the station: the cab file it was built from and
// the phase of the station's step it runs. The
// program finds such blocks by their host binding, then asks this.
#include <memory>

#include "cab/cab_definition.h"

namespace pheagle::cab {

inline constexpr const char* cab_station_binding = "cab_station";

class CabStationUser {
 public:
  virtual ~CabStationUser() = default;
  virtual const std::shared_ptr<const CabDefinition>& cab_definition() const = 0;
  // Which phase of the station's step the block runs (cab/cab_station.h).
  virtual bool reads_inputs() const = 0;    // CabStation::read_inputs
  virtual bool writes_outputs() const = 0;  // CabStation::write_outputs
};

}  // namespace pheagle::cab
