#include "fdm/weather/turbulence_generator.h"

#include <Eigen/Eigenvalues>
#include <numbers>

#include "fdm/weather/small_expm.h"
#include "sim/input_error.h"

namespace pheagle::weather {

namespace {

struct ContinuousChain {
  int n = 0;
  SmallMatrix a, b, c_gust, c_rate;
};

// Controllable canonical form of gain num/den (den degree > num degree).
ContinuousChain realize(const ShapingFilter& f) {
  PHEAGLE_ASSERT(f.den_degree > f.num_degree && f.den_degree <= 3);
  const int n = f.den_degree;
  const double lead = f.den[static_cast<std::size_t>(n)];
  ContinuousChain c;
  c.n = n;
  c.a = SmallMatrix::Zero(n, n);
  c.b = SmallMatrix::Zero(n, 1);
  c.c_gust = SmallMatrix::Zero(1, n);
  for (int i = 0; i + 1 < n; ++i) c.a(i, i + 1) = 1;
  for (int i = 0; i < n; ++i) c.a(n - 1, i) = -f.den[static_cast<std::size_t>(i)] / lead;
  c.b(n - 1, 0) = 1;
  for (int i = 0; i <= f.num_degree; ++i)
    c.c_gust(0, i) = f.gain * f.num[static_cast<std::size_t>(i)] / lead;
  c.c_rate = SmallMatrix::Zero(1, n);
  return c;
}

// Appends x_r' = (y' - x_r) / tau, y' = C A x + C B eta, and the rate
// output sign x_r / V (the derivative along the path, lagged).
ContinuousChain with_rate_lag(const ContinuousChain& m, double tau_s, double sign_over_v) {
  const int n = m.n + 1;
  ContinuousChain c;
  c.n = n;
  c.a = SmallMatrix::Zero(n, n);
  c.a.topLeftCorner(m.n, m.n) = m.a;
  c.a.block(m.n, 0, 1, m.n) = m.c_gust * m.a / tau_s;
  c.a(m.n, m.n) = -1 / tau_s;
  c.b = SmallMatrix::Zero(n, 1);
  c.b.topRows(m.n) = m.b;
  c.b(m.n, 0) = (m.c_gust * m.b)(0, 0) / tau_s;
  c.c_gust = SmallMatrix::Zero(1, n);
  c.c_gust.leftCols(m.n) = m.c_gust;
  c.c_rate = SmallMatrix::Zero(1, n);
  c.c_rate(0, m.n) = sign_over_v;
  return c;
}

DiscreteGustChain discretize(const ContinuousChain& c, double dt_s) {
  const int n = c.n;
  constexpr double kNoiseIntensity = std::numbers::pi;
  SmallMatrix vl = SmallMatrix::Zero(2 * n, 2 * n);
  vl.topLeftCorner(n, n) = -c.a * dt_s;
  vl.topRightCorner(n, n) = c.b * kNoiseIntensity * c.b.transpose() * dt_s;
  vl.bottomRightCorner(n, n) = c.a.transpose() * dt_s;
  const SmallMatrix e = small_expm(vl);
  const SmallMatrix phi = e.bottomRightCorner(n, n).transpose();
  SmallMatrix qd = phi * e.topRightCorner(n, n);
  qd = 0.5 * (qd + qd.transpose()).eval();
  // Qd is positive semidefinite (rank 1 for small dt): a square root from
  // its eigen decomposition, negative round-off clipped, is robust where a
  // Cholesky factor is not.
  Eigen::SelfAdjointEigenSolver<SmallMatrix> eig(qd);
  const SmallMatrix root = eig.eigenvectors() *
                           eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
                           eig.eigenvectors().transpose();
  DiscreteGustChain d;
  d.states = n;
  d.phi.topLeftCorner(n, n) = phi;
  d.noise.topLeftCorner(n, n) = root;
  d.c_gust.leftCols(n) = c.c_gust;
  d.c_rate.leftCols(n) = c.c_rate;
  return d;
}

// x <- Phi x + S n; returns nothing, the caller reads its outputs.
template <class Rng>
void advance(const DiscreteGustChain& c, double* x, Rng& rng) {
  Eigen::Vector4d normals = Eigen::Vector4d::Zero();
  for (int i = 0; i < c.states; ++i) normals[i] = next_normal(rng);
  Eigen::Map<Eigen::Vector4d> state(x);
  state = c.phi * state + c.noise * normals;
}

double output(const Eigen::RowVector4d& c, const double* x) {
  return c.dot(Eigen::Map<const Eigen::RowVector4d>(x));
}

GustSample outputs_of(const TurbulenceModel& m, const double* xu, const double* xp, const double* xvr,
                      const double* xwq) {
  GustSample g;
  g.u_fps = output(m.u.c_gust, xu);
  g.p_radps = output(m.p.c_gust, xp);
  g.v_fps = output(m.vr.c_gust, xvr);
  g.r_radps = output(m.vr.c_rate, xvr);
  g.w_fps = output(m.wq.c_gust, xwq);
  g.q_radps = output(m.wq.c_rate, xwq);
  return g;
}

// One step of the four chains on states (xu, xp, xvr, xwq), 4 numbers each.
template <class Rng>
GustSample step_chains(const TurbulenceModel& m, double* xu, double* xp, double* xvr, double* xwq, Rng& rng) {
  advance(m.u, xu, rng);
  advance(m.p, xp, rng);
  advance(m.vr, xvr, rng);
  advance(m.wq, xwq, rng);
  return outputs_of(m, xu, xp, xvr, xwq);
}

}  // namespace

TurbulenceModel make_turbulence_model(const TurbulenceFilters& f, double dt_s) {
  PHEAGLE_ASSERT(dt_s > 0);
  const double v = f.airspeed_fps;
  TurbulenceModel m;
  m.dt_s = dt_s;
  m.u = discretize(realize(f.u), dt_s);
  m.p = discretize(realize(f.p), dt_s);
  m.vr = discretize(with_rate_lag(realize(f.v), f.r_lag_s, 1.0 / v), dt_s);
  m.wq = discretize(with_rate_lag(realize(f.w), f.q_lag_s, -1.0 / v), dt_s);
  return m;
}

TurbulenceState make_turbulence_state(std::uint64_t seed) {
  TurbulenceState s;
  s.rng = seed_normal_rng(seed);
  return s;
}

GustSample turbulence_step(const TurbulenceModel& m, TurbulenceState& s) {
  return step_chains(m, s.xu.data(), s.xp.data(), s.xvr.data(), s.xwq.data(), s.rng);
}

GustSample turbulence_output(const TurbulenceModel& m, const double* x) {
  return outputs_of(m, x, x + 4, x + 8, x + 12);
}

GustSample turbulence_step(const TurbulenceModel& m, double* filter_states, RandomStream& rng) {
  return step_chains(m, filter_states, filter_states + 4, filter_states + 8, filter_states + 12, rng);
}

}  // namespace pheagle::weather
