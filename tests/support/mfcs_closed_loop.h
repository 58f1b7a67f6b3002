#pragma once
// The helicopter MFCS tests' closed loop, assembled from the plant and the
// per-axis gains independently of the block diagram (the scenario's run is
// compared with it). States [x(8), rate_m(4), att_m(4), heading, height,
// int e(4)], inputs the four rate commands. Per axis i, with the flown rate
// r_i and attitude a_i (rows over the 22 states):
//   rate_m' = (cmd - rate_m) / tau,  att_m' = rate_m,  int e' = att_m - a_i
//   u_control += kc cmd + (km + kr) rate_m + ka att_m + ki int e - kr r_i - ka a_i
#include <array>

#include <Eigen/Dense>

namespace pheagle::testing {

constexpr int kMfcsStates = 22;

struct MfcsAxis {
  int control;                                // column of B
  double L, Bd;                               // on-axis damping and control derivative
  double tau, wn, zeta;                       // command model and error dynamics
  double kc = 0, km = 0, kr = 0, ka = 0, ki = 0;  // the gains the rule gives
};

// The design rule of scenarios/lib/helicopter_mfcs_axis.toml: feedforward inverts the
// on-axis first-order dynamics (L, Bd) of the command model; the error
// dynamics are (s^2 + 2 zeta wn s + wn^2)(s + wn / 4) e = 0 with the integral.
inline MfcsAxis with_gains(MfcsAxis x) {
  const double s = x.wn / 4;
  x.kc = 1 / (x.tau * x.Bd);
  x.km = -(1 / x.tau + x.L) / x.Bd;
  x.kr = (2 * x.zeta * x.wn + s + x.L) / x.Bd;
  x.ka = (x.wn * x.wn + 2 * x.zeta * x.wn * s) / x.Bd;
  x.ki = x.wn * x.wn * s / x.Bd;
  return x;
}

struct ClosedLoop {
  Eigen::MatrixXd a, b;
};

// a, b: the 8-state plant. rate, att: each axis's flown rate and attitude;
// heading (row 16) and height (row 17) integrate rate[2] and rate[3].
inline ClosedLoop mfcs_closed_loop(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                   const std::array<MfcsAxis, 4>& axes,
                                   const std::array<Eigen::RowVectorXd, 4>& rate,
                                   const std::array<Eigen::RowVectorXd, 4>& att) {
  constexpr int n = kMfcsStates;
  ClosedLoop cl{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 4)};
  cl.a.topLeftCorner(8, 8) = a;
  cl.a.row(16) = rate[2];
  cl.a.row(17) = rate[3];
  for (int i = 0; i < 4; ++i) {
    const MfcsAxis& x = axes[static_cast<std::size_t>(i)];
    const auto& r = rate[static_cast<std::size_t>(i)];
    const auto& at = att[static_cast<std::size_t>(i)];
    cl.a(8 + i, 8 + i) = -1 / x.tau;
    cl.b(8 + i, i) = 1 / x.tau;
    cl.a(12 + i, 8 + i) = 1;
    cl.a.row(18 + i) = -at;
    cl.a(18 + i, 12 + i) += 1;
    Eigen::RowVectorXd k = -x.kr * r - x.ka * at;
    k(8 + i) += x.km + x.kr;
    k(12 + i) += x.ka;
    k(18 + i) += x.ki;
    cl.a.topRows(8) += b.col(x.control) * k;
    cl.b.topRows(8).col(i) += b.col(x.control) * x.kc;
  }
  return cl;
}

// Without the command models' states (8..15): the feedback loop proper,
// whose eigenvalues say whether the loop is stable.
inline Eigen::MatrixXd feedback_loop_part(const Eigen::MatrixXd& a) {
  std::array<Eigen::Index, kMfcsStates - 8> keep{};
  std::size_t m = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    if (i < 8 || i >= 16) keep[m++] = i;
  const auto n = static_cast<Eigen::Index>(m);
  Eigen::MatrixXd fb(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c)
      fb(r, c) = a(keep[static_cast<std::size_t>(r)], keep[static_cast<std::size_t>(c)]);
  return fb;
}

}  // namespace pheagle::testing
