#pragma once
// The PCL-812PG register map (offsets from the base, 0x220 in the lab), as
// the thesis's driver used it. Shared by the driver and the simulated card
// so that both speak the same bits.
#include <cstdint>

namespace pheagle::cab::pcl812 {

inline constexpr std::uint16_t ad_low = 4;            // read: low 8 bits of the code
inline constexpr std::uint16_t ad_high = 5;           // read: bits 8-11 in the low nibble, DRDY in bit 4
inline constexpr std::uint16_t gain = 9;              // write: 0 = x1 (the -5..+5 V range)
inline constexpr std::uint16_t mux = 10;              // write: channel 0-15
inline constexpr std::uint16_t mode = 11;             // write: 1 = software trigger, no DMA, no interrupt
inline constexpr std::uint16_t software_trigger = 12; // write anything: start a conversion
inline constexpr std::uint8_t data_not_ready = 0x10;  // in ad_high: set while converting
inline constexpr std::uint8_t mode_software_trigger = 0x01;
inline constexpr int channels = 16;
inline constexpr int bits = 12;

}  // namespace pheagle::cab::pcl812
