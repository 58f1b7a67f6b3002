#pragma once
// What a block bound to the cab station (host binding "cab_station") tells
// the program that opens the station: the cab file it was built from. The
// program finds such blocks by their host binding, then asks this.
#include <memory>

#include "cab/cab_definition.h"

namespace pheagle::cab {

inline constexpr const char* cab_station_binding = "cab_station";

class CabStationUser {
 public:
  virtual ~CabStationUser() = default;
  virtual const std::shared_ptr<const CabDefinition>& cab_definition() const = 0;
};

}  // namespace pheagle::cab
