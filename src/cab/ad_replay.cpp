#include "cab/ad_replay.h"

#include <string>

#include "cab/sim_cab_cards.h"

namespace pheagle::cab {

AdReplay::AdReplay(const std::filesystem::path& csv) {
  for (int ch = 0; ch < pcl812::channels; ++ch) {
    const auto i = static_cast<std::size_t>(ch);
    series_[i] = load_csv_series(csv, "time_s", "ad" + std::to_string(ch) + "_V", "");
    cursors_[i] = std::make_unique<SeriesCursor>(series_[i], Interpolation::linear, Outside::hold, Outside::hold);
  }
}

void AdReplay::apply(double t_s, SimCabCards& cards) {
  for (int ch = 0; ch < pcl812::channels; ++ch) cards.set_ad_input(ch, cursors_[static_cast<std::size_t>(ch)]->at(t_s));
}

}  // namespace pheagle::cab
