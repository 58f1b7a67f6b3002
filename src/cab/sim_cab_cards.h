#pragma once
// The `sim` backend: a register-level model of the lab's three cards on one
// PortBus, answering the same reads and writes as the hardware:
//   - the PCL-812PG A/D: the mux at +10 picks the channel, a write to +12
//     starts a conversion that takes `conversion_polls` reads of +5 (the
//     data-ready bit 0x10 stays set until then), the 12-bit code of the
//     input voltage is then latched in +5 (low nibble) and +4;
//   - two D/A cards: a word at base + 2 x channel sets that channel's code;
//     the output voltage is what the code means on the card's span.
// Ports no card decodes read 0xff, as a floating ISA bus does. A test or a
// window sets the A/D input voltages and reads the D/A output voltages; a
// dead card (fault injection) decodes nothing at all.
#include <array>
#include <cstdint>

#include "cab/card_geometry.h"
#include "cab/pcl812_registers.h"
#include "cab/port_bus.h"

namespace pheagle::cab {

struct SimDaLayout {
  std::uint16_t base = 0x340;
  CardSpan span{16, -5.0, 5.0};
  int channels = 16;
};

struct SimCardLayout {
  std::uint16_t ad_base = 0x220;
  CardSpan ad_span{12, -5.0, 5.0};
  std::array<SimDaLayout, 2> da{SimDaLayout{0x340, {16, -5.0, 5.0}, 16},
                                SimDaLayout{0x300, {12, -5.0, 5.0}, 16}};
  int conversion_polls = 2;  // reads of +5 that still see "not ready"
};

class SimCabCards final : public PortBus {
 public:
  static constexpr int max_da_channels = 16;

  explicit SimCabCards(SimCardLayout layout = {});

  std::uint8_t inb(std::uint16_t port) override;
  void outb(std::uint16_t port, std::uint8_t value) override;
  std::uint16_t inw(std::uint16_t port) override;
  void outw(std::uint16_t port, std::uint16_t value) override;

  // The analogue side, for tests and windows.
  void set_ad_input(int channel, double volts_V);
  double ad_input(int channel) const;
  // `card` is the index in the layout (0: the 16-bit card, 1: the 12-bit one).
  double da_output(int card, int channel) const;
  std::uint16_t da_code(int card, int channel) const;

  // Fault injection: a dead card decodes no register (reads 0xff, ignores writes).
  void set_ad_dead(bool dead) { ad_dead_ = dead; }
  void set_da_dead(int card, bool dead);

  // What the driver did, for register-level tests.
  std::uint8_t ad_gain() const { return gain_; }
  std::uint8_t ad_mode() const { return mode_; }
  std::uint64_t conversions() const { return conversions_; }
  std::uint64_t unmapped_accesses() const { return unmapped_; }

  const SimCardLayout& layout() const { return layout_; }

 private:
  bool in_ad(std::uint16_t port) const;
  int da_card_of(std::uint16_t port) const;  // -1 when no D/A card decodes it

  SimCardLayout layout_;
  std::array<double, pcl812::channels> ad_in_V_{};
  std::uint8_t mux_ = 0;
  std::uint8_t gain_ = 0xff;
  std::uint8_t mode_ = 0xff;
  int polls_left_ = 0;
  bool converting_ = false;
  std::uint16_t latched_ = 0;
  std::uint64_t conversions_ = 0;
  std::uint64_t unmapped_ = 0;
  bool ad_dead_ = false;
  std::array<std::array<std::uint16_t, max_da_channels>, 2> da_codes_{};
  std::array<bool, 2> da_dead_{};
};

}  // namespace pheagle::cab
