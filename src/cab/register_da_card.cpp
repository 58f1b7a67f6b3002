#include "cab/register_da_card.h"

#include "sim/input_error.h"

namespace pheagle::cab {

RegisterDaCard::RegisterDaCard(PortBus& bus, std::uint16_t base, CardSpan span, int channels)
    : bus_(bus), base_(base), span_(span), channels_(channels) {
  PHEAGLE_ASSERT(span_.bits >= 2 && span_.bits <= 16);
}

std::uint32_t RegisterDaCard::write(int channel, double volts_V) {
  PHEAGLE_ASSERT(channel >= 0 && channel < channels_);
  const std::uint32_t code = span_.code_of(volts_V);
  bus_.outw(static_cast<std::uint16_t>(base_ + 2 * channel), static_cast<std::uint16_t>(code));
  return code;
}

}  // namespace pheagle::cab
