#include "sources/csv_replay.h"

#include <cmath>
#include <system_error>

namespace pheagle {

CsvReplay::CsvReplay(std::string name, CsvSeries series, CsvReplayOptions options,
                     std::string unit)
    : Block("csv_replay", std::move(name)), series_(std::move(series)), options_(options) {
  PHEAGLE_ASSERT(!series_.t_s.empty() && series_.t_s.size() == series_.y.size());
  y_ = declare_output("y", 1, std::move(unit), false, "the replayed column at t - start_s");
  start_s_ = declare_param("start_s", options.start_s, "s", true,
                           "time at which the file's time 0 plays (shifts the whole record)");
  cursor_ = declare_cache(1);
}

// The playback of SeriesCursor::at (sources/csv_series.h), with the cursor
// passed in: the block is shared by every run, the cursor is a run's.
double CsvReplay::at(double tau_s, std::size_t& i) const {
  return sample_series(series_.t_s, series_.y, tau_s, options_.interpolation, options_.before, options_.after, i);
}

void CsvReplay::calc_state_outputs(const BlockContext& c) const {
  // The index is kept as a double (a context's cache holds doubles): exact
  // for any row count a file can have.
  double* cursor = c.cache(cursor_);
  std::size_t i = static_cast<std::size_t>(cursor[0]);
  c.out(y_)[0] = at(c.t_s() - c.param(start_s_), i);
  cursor[0] = static_cast<double>(i);
}

std::unique_ptr<CsvReplay> make_csv_replay(const std::string& name, const Config& params,
                                           const LoadContext& load, const std::string& unit) {
  const std::string file = params.string("file");
  std::filesystem::path path(file);
  if (path.is_relative()) path = load.scenario_dir / path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    params.fail("file", "a CSV file (relative to the scenario's folder " +
                            load.scenario_dir.string() + ")",
                "\"" + file + "\" (no such file: " + path.string() + ")");
  const std::string column = params.string("column");
  const std::string time_column = params.string("time_column", "time_s");
  CsvReplayOptions o;
  o.interpolation = params.choice("interpolation", {"linear", "hold"}, "linear") == "hold"
                        ? Interpolation::hold
                        : Interpolation::linear;
  o.before = params.choice("before", {"hold", "zero"}, "hold") == "zero" ? Outside::zero
                                                                         : Outside::hold;
  o.after = params.choice("after", {"hold", "zero"}, "hold") == "zero" ? Outside::zero
                                                                       : Outside::hold;
  o.start_s = params.number("start_s", 0.0, "s");
  return std::make_unique<CsvReplay>(name, load_csv_series(path, time_column, column, unit), o,
                                     unit);
}

}  // namespace pheagle
