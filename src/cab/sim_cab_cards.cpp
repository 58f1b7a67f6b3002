#include "cab/sim_cab_cards.h"

#include "sim/input_error.h"

namespace pheagle::cab {

SimCabCards::SimCabCards(SimCardLayout layout) : layout_(layout) {
  // Power-on: every D/A output at 0 V (mid-scale), as the thesis's card init.
  for (std::size_t c = 0; c < layout_.da.size(); ++c) {
    PHEAGLE_ASSERT(layout_.da[c].channels <= max_da_channels);
    da_codes_[c].fill(static_cast<std::uint16_t>(layout_.da[c].span.code_of(0.0)));
  }
}

bool SimCabCards::in_ad(std::uint16_t port) const {
  return !ad_dead_ && port >= layout_.ad_base && port < layout_.ad_base + 16;
}

int SimCabCards::da_card_of(std::uint16_t port) const {
  for (std::size_t c = 0; c < layout_.da.size(); ++c) {
    const SimDaLayout& d = layout_.da[c];
    if (!da_dead_[c] && port >= d.base && port < d.base + 2 * d.channels) return static_cast<int>(c);
  }
  return -1;
}

std::uint8_t SimCabCards::inb(std::uint16_t port) {
  if (!in_ad(port)) {
    ++unmapped_;
    return 0xff;
  }
  const auto offset = static_cast<std::uint16_t>(port - layout_.ad_base);
  if (offset == pcl812::ad_high) {
    if (converting_ && polls_left_ > 0) {
      --polls_left_;
      return pcl812::data_not_ready;
    }
    converting_ = false;
    return static_cast<std::uint8_t>((latched_ >> 8) & 0x0f);
  }
  if (offset == pcl812::ad_low) return static_cast<std::uint8_t>(latched_ & 0xff);
  return 0;
}

void SimCabCards::outb(std::uint16_t port, std::uint8_t value) {
  if (!in_ad(port)) {
    ++unmapped_;
    return;
  }
  switch (port - layout_.ad_base) {
    case pcl812::mux: mux_ = value & 0x0f; break;
    case pcl812::gain: gain_ = value; break;
    case pcl812::mode: mode_ = value; break;
    case pcl812::software_trigger:
      // The sample is taken at the trigger; the code is ready after the delay.
      latched_ = static_cast<std::uint16_t>(layout_.ad_span.code_of(ad_in_V_[mux_]));
      converting_ = true;
      polls_left_ = layout_.conversion_polls;
      ++conversions_;
      break;
    default: break;
  }
}

std::uint16_t SimCabCards::inw(std::uint16_t port) {
  // D/A cards are write-only: a read sees the floating bus.
  ++unmapped_;
  (void)port;
  return 0xffff;
}

void SimCabCards::outw(std::uint16_t port, std::uint16_t value) {
  const int c = da_card_of(port);
  if (c < 0) {
    ++unmapped_;
    return;
  }
  const auto& d = layout_.da[static_cast<std::size_t>(c)];
  const int channel = (port - d.base) / 2;
  // A 12-bit card decodes only the low 12 bits of the word.
  const auto code = static_cast<std::uint16_t>(value & d.span.max_code());
  da_codes_[static_cast<std::size_t>(c)][static_cast<std::size_t>(channel)] = code;
}

void SimCabCards::set_ad_input(int channel, double volts_V) {
  PHEAGLE_ASSERT(channel >= 0 && channel < pcl812::channels);
  ad_in_V_[static_cast<std::size_t>(channel)] = volts_V;
}

double SimCabCards::ad_input(int channel) const {
  PHEAGLE_ASSERT(channel >= 0 && channel < pcl812::channels);
  return ad_in_V_[static_cast<std::size_t>(channel)];
}

std::uint16_t SimCabCards::da_code(int card, int channel) const {
  PHEAGLE_ASSERT(card >= 0 && card < 2);
  PHEAGLE_ASSERT(channel >= 0 && channel < layout_.da[static_cast<std::size_t>(card)].channels);
  return da_codes_[static_cast<std::size_t>(card)][static_cast<std::size_t>(channel)];
}

double SimCabCards::da_output(int card, int channel) const {
  return layout_.da[static_cast<std::size_t>(card)].span.volts_of(da_code(card, channel));
}

void SimCabCards::set_da_dead(int card, bool dead) {
  PHEAGLE_ASSERT(card >= 0 && card < 2);
  da_dead_[static_cast<std::size_t>(card)] = dead;
}

}  // namespace pheagle::cab
