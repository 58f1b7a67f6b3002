#pragma once
// A D/A card of the lab's kind over a PortBus: one 16-bit word per channel
// at base + 2 x channel, offset binary over the card's span (a 12-bit card
// takes codes 0-4095 in the same word).
#include <cstdint>

#include "cab/card_geometry.h"
#include "cab/converters.h"
#include "cab/port_bus.h"

namespace pheagle::cab {

class RegisterDaCard final : public DaConverter {
 public:
  RegisterDaCard(PortBus& bus, std::uint16_t base, CardSpan span, int channels);

  int channel_count() const override { return channels_; }
  std::uint32_t write(int channel, double volts_V) override;

 private:
  PortBus& bus_;
  std::uint16_t base_;
  CardSpan span_;
  int channels_;
};

}  // namespace pheagle::cab
