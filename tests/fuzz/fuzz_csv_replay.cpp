// CSV replay (sources/csv_series.h): parsed, then played back at times
// around and between the rows, NaN and infinities included.
#include <cmath>
#include <limits>

#include "fuzz_support.h"
#include "sources/csv_series.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pheagle::fuzz::expect_only_input_errors([&] {
    const pheagle::CsvSeries s =
        pheagle::parse_csv_series(pheagle::fuzz::text_of(data, size), "fuzz.csv", "time_s", "elevator_deg", "rad");
    pheagle::SeriesCursor c(s, pheagle::Interpolation::linear, pheagle::Outside::hold, pheagle::Outside::zero);
    pheagle::SeriesCursor h(s, pheagle::Interpolation::hold, pheagle::Outside::zero, pheagle::Outside::hold);
    for (double t : s.t_s) {
      (void)c.at(t);
      (void)h.at(std::nextafter(t, 1e300));
    }
    for (double t : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -1e300, 0.0})
      (void)c.at(t);
  });
}
