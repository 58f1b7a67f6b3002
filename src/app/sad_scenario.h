#pragma once
// A bare SAD file as a scenario, so `pheagle modes aircraft/navion.sad` (and
// trim, linearize) works without writing one: the 6-DOF from that SAD, hands
// off, at the SAD's own trim point (its altitude and U1: an empty [trim]).
// The propeller table beside the SAD, if any, is its engine (sixdof block).
#include <filesystem>
#include <string>

namespace pheagle {

// True for a path whose extension is .sad (any case).
bool is_sad_file(const std::filesystem::path& path);

// The scenario TOML text flying that SAD (absolute path inside, so the text
// loads from any folder).
std::string sad_scenario_text(const std::filesystem::path& sad_path);

}  // namespace pheagle
