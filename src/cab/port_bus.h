#pragma once
// The x86 I/O port space as the cab's cards see it: byte and word reads and
// writes on a 16-bit address. The register drivers (pcl812_ad_card.h,
// register_da_card.h) are written once against this, and run unchanged on
// the register-level simulation (sim_cab_cards.h) and on real ports
// (port_io_bus.h).
#include <cstdint>

namespace pheagle::cab {

class PortBus {
 public:
  virtual ~PortBus() = default;
  virtual std::uint8_t inb(std::uint16_t port) = 0;
  virtual void outb(std::uint16_t port, std::uint8_t value) = 0;
  virtual std::uint16_t inw(std::uint16_t port) = 0;
  virtual void outw(std::uint16_t port, std::uint16_t value) = 0;
};

}  // namespace pheagle::cab
