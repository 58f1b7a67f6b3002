#pragma once
// The PCL-812PG A/D protocol over a PortBus: select the channel at +10,
// trigger at +12, poll +5 until the data-ready bit (0x10) clears, then read
// +5 (high nibble) and +4 (low byte). A card whose bit never clears is given
// `max_polls` reads and then counted as a fault; the channel keeps its last
// value, so a dead card never hangs the step.
#include <array>
#include <cstdint>

#include "cab/card_geometry.h"
#include "cab/converters.h"
#include "cab/pcl812_registers.h"
#include "cab/port_bus.h"

namespace pheagle::cab {

class Pcl812AdCard final : public AdConverter {
 public:
  Pcl812AdCard(PortBus& bus, std::uint16_t base, CardSpan span, int max_polls);

  // Gain x1 and software-trigger mode, as the thesis's PCLabCardInit.
  void initialize();

  int channel_count() const override { return pcl812::channels; }
  AdSample read(int channel) override;
  std::uint64_t fault_count() const override { return faults_; }

 private:
  PortBus& bus_;
  std::uint16_t base_;
  CardSpan span_;
  int max_polls_;
  std::uint64_t faults_ = 0;
  std::array<AdSample, pcl812::channels> last_{};
};

}  // namespace pheagle::cab
