#pragma once
// Writing trim and linearization results: aligned text tables with names and
// units, a scenario-ready "state_space" block table (TOML) so `pheagle run`
// can fly the linear model, and JSON (nlohmann_json, like analysis_json.h).
//
// The TOML is the parameter table of a state_space block (fdm/state_space.h):
//   type = "state_space", state_names, input_names, output_names, A, B, C, D,
//   note, source
// with every number in %.17g (exact for doubles). Port names must be plain
// names, so a diagram signal "aircraft.q_radps" becomes "q_radps" when that
// is unique in the list, else "aircraft_q_radps".
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/archangel.h"
#include "fdm/state_space.h"
#include "fdm/trim.h"

namespace pheagle {
// In pheagle (ADL for LinearModel and TrimResult).
void to_json(nlohmann::json& j, const LinearModel& m);
void to_json(nlohmann::json& j, const TrimResult& t);
}  // namespace pheagle

namespace pheagle::analysis {

void to_json(nlohmann::json& j, const DimensionalDerivatives& d);

// "A (n x n), rows/columns: ..." tables with names, %.6g.
std::string format_linear_model(const LinearModel& m, const std::string& title);
std::string format_trim(const TrimResult& t);
// The SAD's analytic derivatives assume wings-level flight; trim_phi_rad != 0
// (a turn) adds a note saying the table is not the trimmed condition.
std::string format_derivatives(const DimensionalDerivatives& d, double trim_phi_rad = 0.0);

// Plain port names from signal names (see above).
std::vector<std::string> port_names(const std::vector<std::string>& names);
// The block table; `header` becomes leading comment lines.
std::string state_space_toml(const LinearModel& m, const std::string& header);

}  // namespace pheagle::analysis
