#pragma once
// The MFCS tests' yardstick: a first-order rate-command model's response to
// the helicopter scenarios' doublet (amplitude amp for 1 s from t0, then -amp
// for 1 s), in closed form, and how far a flown axis strays from it.
//   rate_m(t) = amp [h(t - t0) - 2 h(t - t0 - 1) + h(t - t0 - 2)],  h(s) = 1 - exp(-s/tau)
//   att_m(t)  = the same with h(s) = s - tau (1 - exp(-s/tau))      (its integral)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

namespace pheagle::testing {

// The scenarios' input: amp for 1 s from t0, then -amp for 1 s.
inline double doublet_input(double t, double t0, double amp) {
  if (t >= t0 && t < t0 + 1) return amp;
  if (t >= t0 + 1 && t < t0 + 2) return -amp;
  return 0;
}

// x' = a x + b u from rest, u = [pitch doublet at 1 s, roll doublet at 8 s,
// 0, 0] (the MFCS scenarios' commands), by RK4 at dt: the state after each
// of n steps. An integration of the closed-loop matrices independent of the
// block diagram, to compare the scenario's run with.
inline std::vector<Eigen::VectorXd> closed_loop_doublets_rk4(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                                             double dt, std::size_t n, double amp) {
  auto f = [&](double t, const Eigen::VectorXd& s) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(b.cols());
    u(0) = doublet_input(t, 1, amp), u(1) = doublet_input(t, 8, amp);
    return Eigen::VectorXd(a * s + b * u);
  };
  std::vector<Eigen::VectorXd> out;
  out.reserve(n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Eigen::VectorXd k1 = f(t, x), k2 = f(t + dt / 2, x + dt / 2 * k1), k3 = f(t + dt / 2, x + dt / 2 * k2),
                          k4 = f(t + dt, x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    out.push_back(x);
  }
  return out;
}

struct RunVsMatrix {
  double worst = 0;  // largest |theta or phi flown - the matrix's|
  double peak = 0;   // largest |theta| of the matrix's run
};

// A scenario's theta and phi against closed_loop_doublets_rk4's states
// i_theta and i_phi, step for step.
inline RunVsMatrix compare_with_matrix(const std::vector<double>& theta, const std::vector<double>& phi,
                                       const std::vector<Eigen::VectorXd>& xs, Eigen::Index i_theta,
                                       Eigen::Index i_phi) {
  RunVsMatrix r;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    r.worst = std::max({r.worst, std::abs(theta[k] - xs[k](i_theta)), std::abs(phi[k] - xs[k](i_phi))});
    r.peak = std::max(r.peak, std::abs(xs[k](i_theta)));
  }
  return r;
}

inline double doublet_model_rate(double t, double t0, double amp, double tau) {
  auto h = [&](double s) { return s > 0 ? 1 - std::exp(-s / tau) : 0.0; };
  return amp * (h(t - t0) - 2 * h(t - t0 - 1) + h(t - t0 - 2));
}

inline double doublet_model_att(double t, double t0, double amp, double tau) {
  auto h = [&](double s) { return s > 0 ? s - tau * (1 - std::exp(-s / tau)) : 0.0; };
  return amp * (h(t - t0) - 2 * h(t - t0 - 1) + h(t - t0 - 2));
}

struct DoubletTracking {
  double rate_error = 0, att_error = 0;  // largest |flown - model|
  double rate_peak = 0, att_peak = 0;    // largest |model|
  double cross = 0;                      // largest |attitude of the other axis|
};

inline DoubletTracking track_doublet(const std::vector<double>& t, const std::vector<double>& rate,
                                     const std::vector<double>& att, const std::vector<double>& other_att, double t0,
                                     double amp, double tau) {
  DoubletTracking d;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double rm = doublet_model_rate(t[k], t0, amp, tau), am = doublet_model_att(t[k], t0, amp, tau);
    d.rate_error = std::max(d.rate_error, std::abs(rate[k] - rm));
    d.rate_peak = std::max(d.rate_peak, std::abs(rm));
    d.att_error = std::max(d.att_error, std::abs(att[k] - am));
    d.att_peak = std::max(d.att_peak, std::abs(am));
    d.cross = std::max(d.cross, std::abs(other_att[k]));
  }
  return d;
}

// The MFCS tests' pass mark: rate and attitude within 3 % of the model's
// peaks, the other axis within 5 % of the attitude peak, and an attitude
// peak above min_att_peak_rad (the doublet did command a real motion).
inline void expect_follows_model(const DoubletTracking& d, const char* what, double min_att_peak_rad) {
  std::printf("%s: rate error %.2f %%, attitude error %.2f %%, other axis %.2f %% of the attitude peak\n", what,
              100 * d.rate_error / d.rate_peak, 100 * d.att_error / d.att_peak, 100 * d.cross / d.att_peak);
  EXPECT_GT(d.att_peak, min_att_peak_rad) << what;
  EXPECT_LT(d.rate_error, 0.03 * d.rate_peak) << what;
  EXPECT_LT(d.att_error, 0.03 * d.att_peak) << what;
  EXPECT_LT(d.cross, 0.05 * d.att_peak) << what;
}

}  // namespace pheagle::testing
