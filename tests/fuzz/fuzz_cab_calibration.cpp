// `pheagle cab calibrate` (cab/cab_calibration.h): a cab file that loads has
// each A/D channel's calibration rewritten in place; the rewritten text must
// load again and carry the new calibration (the command refuses to write a
// file that would not load, so a text it breaks is a finding).
#include <cmath>
#include <utility>
#include <vector>

#include "cab/cab_calibration.h"
#include "cab/cab_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::cab;
  return pheagle::fuzz::expect_only_input_errors([&] {
    const std::string text = pheagle::fuzz::text_of(data, size);
    const CabDefinition cab = parse_cab(text, "fuzz_cab.toml");
    // Every channel rewritten, then one load of the result (a load per
    // channel made the shipped file alone take seconds under ASan).
    std::string updated = text;
    std::vector<std::pair<int, ChannelCalibration>> written;
    double v = 1.0;
    for (const AdChannel& ch : cab.ad_channels) {
      const bool centred = ch.min < 0.0 && ch.max > 0.0;
      // Readings as a pilot's controls give them: a negated channel reads
      // its max end at the lower voltage.
      const CalibrationReadings r{0.1 * v, -4.0 + 0.1 * v, 4.5 - 0.1 * v};
      const ChannelCalibration c = calibration_from(ch.negate ? CalibrationReadings{r.centre_V, r.at_max_V, r.at_min_V} : r,
                                                    centred, 0.05);
      updated = with_calibration(updated, ch.channel, c);
      written.emplace_back(ch.channel, c);
      v += 1.0;
    }
    if (written.empty()) return;
    const CabDefinition again = parse_cab(updated, "fuzz_cab_calibrated.toml");
    for (const auto& [channel, c] : written) {
      bool found = false;
      for (const AdChannel& a : again.ad_channels)
        if (a.channel == channel) {
          found = true;
          pheagle::fuzz::require(std::abs(a.calibration.centre_V - c.calibration.centre_V) < 1e-3 &&
                                     std::abs(a.calibration.low_V - c.calibration.low_V) < 1e-3 &&
                                     std::abs(a.calibration.high_V - c.calibration.high_V) < 1e-3 &&
                                     a.negate == c.negate,
                                 "the rewritten cab file carries the new calibration");
        }
      pheagle::fuzz::require(found, "the rewritten cab file keeps the channel");
    }
  });
}
