#pragma once
// The `port` backend's bus: real x86 I/O ports through ioperm(2) and
// inb/outb/inw/outw (sys/io.h), granted only for the cards' own address
// ranges. ioperm needs root or CAP_SYS_RAWIO; when it is refused the
// constructor throws std::runtime_error saying how to grant it. On a
// machine that is not x86 the bus cannot be built and says so.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cab/port_bus.h"

namespace pheagle::cab {

struct PortRange {
  std::uint16_t base = 0;
  std::uint16_t length = 0;
};

class PortIoBus final : public PortBus {
 public:
  explicit PortIoBus(std::vector<PortRange> ranges);
  ~PortIoBus() override;
  PortIoBus(const PortIoBus&) = delete;
  PortIoBus& operator=(const PortIoBus&) = delete;

  std::uint8_t inb(std::uint16_t port) override;
  void outb(std::uint16_t port, std::uint8_t value) override;
  std::uint16_t inw(std::uint16_t port) override;
  void outw(std::uint16_t port, std::uint16_t value) override;

 private:
  std::vector<PortRange> ranges_;
};

struct CabDefinition;
// The I/O ports of the cab file's three cards.
std::vector<PortRange> card_port_ranges(const CabDefinition& cab);

// Whether ioperm would grant `ranges` here, touching no port (for `cab
// list`); `why` says what refused it.
bool port_access_available(const std::vector<PortRange>& ranges, std::string& why);

// The message for a refused ioperm (errno text), also used by `cab list`.
std::string port_permission_advice(const std::string& reason);

}  // namespace pheagle::cab
