#include "cab/port_io_bus.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "cab/cab_cards.h"
#include "cab/register_cab_cards.h"

#if defined(__x86_64__) || defined(__i386__)
#include <sys/io.h>
#define PHEAGLE_HAVE_PORT_IO 1
#endif

namespace pheagle::cab {

std::string port_permission_advice(const std::string& reason) {
  return fmt::format(
      "the port backend cannot reach the cards' I/O ports ({}): run as root, or grant the "
      "program CAP_SYS_RAWIO once with `sudo setcap cap_sys_rawio+ep $(command -v pheagle)`; "
      "use --backend sim to run without the cards",
      reason);
}

#if PHEAGLE_HAVE_PORT_IO

PortIoBus::PortIoBus(std::vector<PortRange> ranges) : ranges_(std::move(ranges)) {
  for (std::size_t i = 0; i < ranges_.size(); ++i) {
    if (ioperm(ranges_[i].base, ranges_[i].length, 1) != 0) {
      const std::string why = fmt::format("ioperm(0x{:x}, {}) failed: {}", ranges_[i].base,
                                          ranges_[i].length, std::strerror(errno));
      for (std::size_t j = 0; j < i; ++j) ioperm(ranges_[j].base, ranges_[j].length, 0);
      throw std::runtime_error(port_permission_advice(why));
    }
  }
}

PortIoBus::~PortIoBus() {
  for (const PortRange& r : ranges_) ioperm(r.base, r.length, 0);
}

std::uint8_t PortIoBus::inb(std::uint16_t port) { return ::inb(port); }
void PortIoBus::outb(std::uint16_t port, std::uint8_t value) { ::outb(value, port); }
std::uint16_t PortIoBus::inw(std::uint16_t port) { return ::inw(port); }
void PortIoBus::outw(std::uint16_t port, std::uint16_t value) { ::outw(value, port); }

bool port_access_available(const std::vector<PortRange>& ranges, std::string& why) {
  for (const PortRange& r : ranges) {
    if (ioperm(r.base, r.length, 1) != 0) {
      why = fmt::format("ioperm(0x{:x}, {}) failed: {}", r.base, r.length, std::strerror(errno));
      return false;
    }
    ioperm(r.base, r.length, 0);
  }
  return true;
}

#else

bool port_access_available(const std::vector<PortRange>&, std::string& why) {
  why = "not an x86 machine";
  return false;
}

PortIoBus::PortIoBus(std::vector<PortRange> ranges) : ranges_(std::move(ranges)) {
  throw std::runtime_error("the port backend needs an x86 machine (ISA I/O ports); use sim or comedi");
}
PortIoBus::~PortIoBus() = default;
std::uint8_t PortIoBus::inb(std::uint16_t) { return 0xff; }
void PortIoBus::outb(std::uint16_t, std::uint8_t) {}
std::uint16_t PortIoBus::inw(std::uint16_t) { return 0xffff; }
void PortIoBus::outw(std::uint16_t, std::uint16_t) {}

#endif

std::vector<PortRange> card_port_ranges(const CabDefinition& cab) {
  std::vector<PortRange> ranges{{cab.ad.base, 16}};
  for (const CardConfig& d : cab.da) ranges.push_back({d.base, static_cast<std::uint16_t>(2 * d.channels)});
  return ranges;
}

std::unique_ptr<CabCards> open_port_cards(const CabDefinition& cab) {
  auto bus = std::make_unique<PortIoBus>(card_port_ranges(cab));
  return std::make_unique<RegisterCabCards>(
      cab, std::move(bus),
      fmt::format("I/O ports: A/D at 0x{:x}, D/A at 0x{:x} and 0x{:x}", cab.ad.base, cab.da[0].base, cab.da[1].base));
}

}  // namespace pheagle::cab
