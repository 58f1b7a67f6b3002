// A/D replay CSVs (cab/ad_replay.h): loaded from a file and played into the
// simulated A/D card at times around and between the rows.
#include <cmath>
#include <limits>

#include "cab/ad_replay.h"
#include "cab/sim_cab_cards.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = pheagle::fuzz::scratch_file("ad_replay.csv");
  pheagle::fuzz::write_file(file, pheagle::fuzz::text_of(data, size));
  return pheagle::fuzz::expect_only_input_errors([&] {
    pheagle::cab::AdReplay replay(file);
    pheagle::cab::SimCabCards cards;
    const double end = replay.end_s();
    for (double t : {-1.0, 0.0, 0.5 * end, end, std::nextafter(end, 1e300), 1e300,
                     std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
      replay.apply(t, cards);
  });
}
