#include "cab/pcl812_ad_card.h"

#include "sim/input_error.h"

namespace pheagle::cab {

Pcl812AdCard::Pcl812AdCard(PortBus& bus, std::uint16_t base, CardSpan span, int max_polls)
    : bus_(bus), base_(base), span_(span), max_polls_(max_polls) {
  PHEAGLE_ASSERT(max_polls_ > 0);
  PHEAGLE_ASSERT(span_.bits == pcl812::bits);
}

void Pcl812AdCard::initialize() {
  bus_.outb(static_cast<std::uint16_t>(base_ + pcl812::gain), 0x00);
  bus_.outb(static_cast<std::uint16_t>(base_ + pcl812::mode), pcl812::mode_software_trigger);
}

AdSample Pcl812AdCard::read(int channel) {
  PHEAGLE_ASSERT(channel >= 0 && channel < pcl812::channels);
  AdSample& last = last_[static_cast<std::size_t>(channel)];
  bus_.outb(static_cast<std::uint16_t>(base_ + pcl812::mux), static_cast<std::uint8_t>(channel));
  bus_.outb(static_cast<std::uint16_t>(base_ + pcl812::software_trigger), 0xff);
  for (int poll = 0; poll < max_polls_; ++poll) {
    const std::uint8_t high = bus_.inb(static_cast<std::uint16_t>(base_ + pcl812::ad_high));
    if (high & pcl812::data_not_ready) continue;
    // The low byte is read after the high byte that reported ready: the
    // order the card latches the result in.
    const std::uint8_t low = bus_.inb(static_cast<std::uint16_t>(base_ + pcl812::ad_low));
    last.counts = (static_cast<std::uint32_t>(high & 0x0f) << 8) | low;
    last.volts_V = span_.volts_of(last.counts);
    last.fresh = true;
    return last;
  }
  ++faults_;
  last.fresh = false;
  return last;
}

}  // namespace pheagle::cab
