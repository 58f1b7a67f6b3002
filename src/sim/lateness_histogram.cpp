#include "sim/lateness_histogram.h"

#include <algorithm>
#include <cmath>

namespace pheagle {

void LatenessHistogram::add(double lateness_us) {
  const double clamped = std::clamp(lateness_us / bin_us_, 0.0, static_cast<double>(bins_.size() - 1));
  ++bins_[static_cast<std::size_t>(clamped)];
  ++count_;
  max_us_ = std::max(max_us_, lateness_us);
}

double LatenessHistogram::percentile_us(double p) const {
  if (count_ == 0) return 0;
  const auto want = std::max(1L, static_cast<long>(std::ceil(p * static_cast<double>(count_))));
  long seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= want) return static_cast<double>(i) * bin_us_;
  }
  return static_cast<double>(bins_.size() - 1) * bin_us_;
}

}  // namespace pheagle
