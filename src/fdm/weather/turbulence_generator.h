#pragma once
// Continuous turbulence in discrete time: the shaping filters of
// turbulence_filters.h driven by seeded Gaussian white noise, discretized
// exactly for a fixed step (Van Loan, "Computing integrals involving the
// matrix exponential", IEEE TAC 1978): each chain x' = A x + B eta, with
// eta white of intensity pi (one-sided density 1 per rad/s), becomes
//     x[k+1] = Phi x[k] + S n[k],   Phi = e^(A dt),   S S^T = Qd,
//     Qd = integral_0^dt e^(A t) B pi B^T e^(A^T t) dt,   n[k] ~ N(0, I)
// so the samples have exactly the covariance and spectrum (aliased at the
// sampling rate) of the continuous process, at any step size.
//
// Four independent chains: u; p; v with its rate lag giving r; w with its
// rate lag giving q (q_g and r_g are derived from w_g and v_g, as the
// standard has them). Each has at most 4 states.
//
// The model (TurbulenceModel) is built once per flight condition (airspeed,
// altitude band, severity) and is immutable; the state is a plain struct
// (filter states and the generator's words) that a snapshot can copy.
// turbulence_step allocates nothing and cannot throw.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "fdm/weather/normal_rng.h"
#include "fdm/weather/turbulence_filters.h"

namespace pheagle::weather {

struct DiscreteGustChain {
  int states = 0;
  Eigen::Matrix4d phi = Eigen::Matrix4d::Zero();
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();  // S: state increment per unit normal
  Eigen::RowVector4d c_gust = Eigen::RowVector4d::Zero();  // the translational output
  Eigen::RowVector4d c_rate = Eigen::RowVector4d::Zero();  // the rotational output (0 if none)
};

struct TurbulenceModel {
  DiscreteGustChain u, p, vr, wq;
  double dt_s = 0;
};

struct TurbulenceState {
  NormalRngState rng;
  std::array<double, 4> xu{}, xp{}, xvr{}, xwq{};
};

// Gust velocities (ft/s) along the body axes (the standard's axes are
// those of the mean relative wind; for small alpha and beta the same), and
// the air's rotation rates (rad/s).
struct GustSample {
  double u_fps = 0, v_fps = 0, w_fps = 0;
  double p_radps = 0, q_radps = 0, r_radps = 0;
};

// dt must be positive (PHEAGLE_ASSERT).
TurbulenceModel make_turbulence_model(const TurbulenceFilters& filters, double dt_s);

// Filter states at zero (quiet air that turns turbulent over a scale length).
TurbulenceState make_turbulence_state(std::uint64_t seed);

// Advances one step and returns the gusts at the new time.
GustSample turbulence_step(const TurbulenceModel& model, TurbulenceState& state);

// The same with the filter states as kTurbulenceFilterStates numbers (the
// u, p, v-r and w-q chains, 4 each, in that order: a block's discrete
// states) and the noise from a context's stream.
inline constexpr int kTurbulenceFilterStates = 16;
GustSample turbulence_step(const TurbulenceModel& model, double* filter_states, RandomStream& rng);
// The gusts of such filter states, without stepping.
GustSample turbulence_output(const TurbulenceModel& model, const double* filter_states);

}  // namespace pheagle::weather
