#include "app/scenario_recording.h"

#include <cmath>

#include <fmt/format.h>

#include "sim/input_error.h"

namespace pheagle {

std::vector<RecordedSignal> recorded_signals(const Diagram& diagram, const RecordSettings& record) {
  std::vector<RecordedSignal> cols;
  cols.reserve(record.columns.size());
  for (const auto& c : record.columns) cols.push_back({c.column, diagram.find_signal_or_input(c.signal)});
  return cols;
}

int record_every_steps(const RecordSettings& record, double dt_s, const std::string& scenario_file) {
  if (record.rate_hz <= 0) return 1;
  const double e = 1.0 / (record.rate_hz * dt_s);
  // A rate of 1e-300 Hz is no step count: refused before any conversion.
  const int every = e >= 0.5 && e < 1e9 ? static_cast<int>(std::lround(e)) : 0;
  if (every < 1 || std::abs(e - every) > 1e-6)
    throw InputError(record.rate_at.file.empty() ? SourcePlace{scenario_file, 0, 0} : record.rate_at, "record.rate_hz",
                     fmt::format("a rate that divides the step rate {:g} Hz", 1.0 / dt_s),
                     fmt::format("{:g} Hz", record.rate_hz));
  return every;
}

}  // namespace pheagle
