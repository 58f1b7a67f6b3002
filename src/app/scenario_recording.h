#pragma once
// A scenario's [record] table made concrete for one simulation: the columns
// resolved against the diagram, and the rate as a whole number of steps.
// `pheagle run` and `pheagle fly` both record through this, so they write
// the same columns at the same rate.
#include <string>
#include <vector>

#include "io/csv_recorder.h"
#include "app/scenario.h"

namespace pheagle {

// Resolves every column ("block.port[i]" or a block input) to where it sits
// in every context of `diagram` (the recorder reads the context of the
// Simulation it observes); InputError for an unknown signal.
std::vector<RecordedSignal> recorded_signals(const Diagram& diagram, const RecordSettings& record);

// 1 / (rate_hz dt) steps per row (1 when rate_hz is 0). InputError naming
// the scenario file when the rate does not divide the step rate.
int record_every_steps(const RecordSettings& record, double dt_s, const std::string& scenario_file);

}  // namespace pheagle
