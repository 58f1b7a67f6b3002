#pragma once
// A/D replay: a CSV of channel voltages (columns time_s, ad0_V .. ad15_V,
// read with the project's CSV reader, src/sources/csv_series.h) drives the
// simulated A/D card's inputs, so a bench test of the whole chain needs no
// hardware. Linear between rows; before the first and after the last row
// the end values hold. apply() allocates nothing.
#include <array>
#include <filesystem>
#include <memory>

#include "cab/pcl812_registers.h"
#include "sources/csv_series.h"

namespace pheagle::cab {

class SimCabCards;

class AdReplay {
 public:
  // Throws InputError naming the file, line and column of a missing column or bad cell.
  explicit AdReplay(const std::filesystem::path& csv);
  AdReplay(const AdReplay&) = delete;
  AdReplay& operator=(const AdReplay&) = delete;

  // Sets every A/D input of `cards` to the file's voltages at `t_s`.
  void apply(double t_s, SimCabCards& cards);
  double end_s() const { return series_[0].t_s.empty() ? 0.0 : series_[0].t_s.back(); }

 private:
  std::array<CsvSeries, pcl812::channels> series_;
  std::array<std::unique_ptr<SeriesCursor>, pcl812::channels> cursors_;
};

}  // namespace pheagle::cab
