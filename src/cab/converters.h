#pragma once
// What the cab cycle needs from a card, whatever drives it: an A/D converter
// that reads one channel in volts and a D/A converter that writes one
// channel in volts. The register cards (PCL-812PG A/D, the 16- and 12-bit
// D/A cards) implement these over a PortBus; the comedi backend implements
// them over libcomedi. Calls run inside the step: no allocation, no throw,
// bounded time.
#include <cstdint>

namespace pheagle::cab {

struct AdSample {
  std::uint32_t counts = 0;  // raw converter code (0 .. max_count)
  double volts_V = 0.0;
  bool fresh = false;        // false: the card did not answer, the last value is held
};

class AdConverter {
 public:
  virtual ~AdConverter() = default;
  virtual int channel_count() const = 0;
  // Converts one channel. On a timeout the channel's last sample is
  // returned with fresh = false and the fault is counted.
  virtual AdSample read(int channel) = 0;
  virtual std::uint64_t fault_count() const = 0;
};

class DaConverter {
 public:
  virtual ~DaConverter() = default;
  virtual int channel_count() const = 0;
  // Writes the code nearest `volts_V` (clamped to the card's range) and
  // returns the code written.
  virtual std::uint32_t write(int channel, double volts_V) = 0;
};

}  // namespace pheagle::cab
