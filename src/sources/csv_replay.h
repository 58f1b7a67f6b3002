#pragma once
// CsvReplay: plays one column of a CSV file as a signal (a recorded stick
// input, a hand-made control schedule, a flight test record).
//
// @system
//   name: csv_replay
//   output_ports:
//     y (size 1, unit from the `unit` key, "" by default): the column's value
//       at t - start_s; a state output (depends on time only)
//   states: none
// @endsystem
//
// Equations (sources/csv_series.h), tau = t - start_s:
//   linear: y = y_i + (y_i+1 - y_i) (tau - t_i) / (t_i+1 - t_i),  t_i <= tau < t_i+1
//   hold:   y = y_i
//   before the first row / after the last: that row's value (hold) or 0 (zero)
//
// Scenario keys:
//   file           CSV path, relative to the scenario's folder
//   column         the column to play; a known unit suffix (elevator_deg)
//                  converts it to `unit`
//   time_column    ["time_s"] times, converted to s when suffixed (time_ms)
//   interpolation  ["linear"] | "hold"
//   before, after  ["hold"] | "zero"
//   start_s        [0] when the file's time 0 plays (a parameter)
//   unit           [""] the output's unit
// The file is read and checked once, when the block is made; bad files,
// missing columns, decreasing times and non-numeric cells are InputErrors
// naming the CSV file, line and column.
// The series is shared by every run; the search cursor (the interval of the
// last look-up, so a forward step costs O(1)) is per run, in a cache slot of
// the context, so N contexts replay the same file on N threads.
#include <cstddef>
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"
#include "sim/config.h"
#include "sources/csv_series.h"

namespace pheagle {

struct CsvReplayOptions {
  Interpolation interpolation = Interpolation::linear;
  Outside before = Outside::hold;
  Outside after = Outside::hold;
  double start_s = 0;
};

class CsvReplay final : public Block {
 public:
  CsvReplay(std::string name, CsvSeries series, CsvReplayOptions options, std::string unit);

  const CsvSeries& series() const { return series_; }

  void calc_state_outputs(const BlockContext& c) const override;

 private:
  // The series at tau (file time), walking from interval *i (updated).
  double at(double tau_s, std::size_t& i) const;

  CsvSeries series_;
  CsvReplayOptions options_;  // options_.start_s is only the value at load: see start_s_
  OutputPort y_;
  Param start_s_;
  CacheSlot cursor_;  // [0]: i of the interval [t_i, t_i+1) of the last look-up
};

// Builds from the scenario keys above; `unit` is the output unit.
std::unique_ptr<CsvReplay> make_csv_replay(const std::string& name, const Config& params,
                                           const LoadContext& load, const std::string& unit);

}  // namespace pheagle
