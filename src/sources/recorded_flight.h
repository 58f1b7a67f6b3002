#pragma once
// recorded_flight: a vehicle played back from a CSV file, a recorded run
// (`pheagle run`'s run.csv) or any file with time_s and the state columns
// (flight-test data), so the views, the HUD and the publishing blocks draw
// and send it as a live flight (`pheagle replay`).
//
// Outputs carry the 6-DOF's names and units: north_ft, east_ft, alt_ft,
// phi_rad, theta_rad, psi_rad (required columns), quat (from the Euler
// angles, 3-2-1, scalar first), and, when the file has them (else 0):
// u_fps, v_fps, w_fps, p_radps, q_radps, r_radps, vt_fps, alpha_rad,
// beta_rad, qbar_psf, nz_g (1 when absent), ny_g, elevator_rad, aileron_rad,
// rudder_rad, throttle; vnorth/veast/vdown_fps from the file or, when
// absent, v_NED = C_bN^T v_body. Columns play back linearly between rows
// (csv_series.h); psi is unwrapped at load so a heading through +-180 deg
// interpolates the short way. No state: the output is a function of time.
// Parameters: file (relative to the scenario), time_column (time_s),
// start_s (tunable: the file's time 0 plays at start_s).
#include <memory>
#include <string>

#include "sim/block_registry.h"

namespace pheagle {

BlockType recorded_flight_block_type();

// The last time of a recorded file's time column (what a replay lasts).
double recorded_flight_duration_s(const std::string& csv_file, const std::string& time_column = "time_s");
// The mean step between rows, the replay's base step (a replay of a run
// recorded every step lands on every row).
double recorded_flight_step_s(const std::string& csv_file, const std::string& time_column = "time_s");

}  // namespace pheagle
