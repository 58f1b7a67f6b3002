#pragma once
// Wake-up lateness of a paced loop, for percentiles over a run of any length
// without storing every sample: by default 1 us bins up to 20 ms (a last bin
// holds anything later), allocated once at construction, so adding a sample
// in the loop allocates nothing. Percentiles are exact to the bin. Other
// delays use other bins (the fly window's stick-to-frame: 0.1 ms to 200 ms).
#include <cstdint>
#include <vector>

namespace pheagle {

class LatenessHistogram {
 public:
  static constexpr std::size_t kBins = 20000;  // 1 us each: 0 .. 20 ms

  explicit LatenessHistogram(double bin_us = 1, std::size_t bins = kBins) : bin_us_(bin_us), bins_(bins + 1, 0) {}
  void add(double lateness_us);
  long count() const { return count_; }
  double max_us() const { return max_us_; }
  // The smallest bin edge (us) at or below which a fraction p of the samples
  // lie (p in 0..1); 0 when empty.
  double percentile_us(double p) const;

 private:
  double bin_us_;
  std::vector<std::uint32_t> bins_;
  long count_ = 0;
  double max_us_ = 0;
};

}  // namespace pheagle
