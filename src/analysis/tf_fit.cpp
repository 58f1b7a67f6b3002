#include "analysis/tf_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "sim/input_error.h"

namespace pheagle::analysis {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct Point {
  double w_radps;
  std::complex<double> h;
  double weight;  // W_g
};

std::vector<Point> select_points(const FrequencyResponse& r, const FitOptions& o) {
  if (r.freq_radps.size() != r.h.size() || r.h.size() != r.coherence.size()) {
    throw InputError(SourcePlace{}, "frequency response arrays",
                     "frequency, H and coherence of equal length",
                     fmt::format("{}, {}, {}", r.freq_radps.size(), r.h.size(), r.coherence.size()));
  }
  std::vector<Point> pts;
  for (std::size_t i = 0; i < r.h.size(); ++i) {
    const double w = r.freq_radps[i];
    if (r.coherence[i] < o.min_coherence || w < o.w_min_radps || w > o.w_max_radps) continue;
    if (std::abs(r.h[i]) <= 0.0) continue;
    const double wg = 1.58 * (1.0 - std::exp(-r.coherence[i]));
    pts.push_back({w, r.h[i], wg * wg});
  }
  return pts;
}

// Parameter vector <-> model.
// p = [log|K|, (log T | log wn, log zeta | log T_theta2, log wn, log zeta), (tau)].
struct Layout {
  TfModelKind kind;
  bool delay;
  double sign;
  int size() const {
    int base = 3;
    if (kind == TfModelKind::Gain) base = 1;
    if (kind == TfModelKind::FirstOrder) base = 2;
    if (kind == TfModelKind::SecondOrderZero) base = 4;
    return base + (delay ? 1 : 0);
  }
  LowOrderTf model(const Eigen::VectorXd& p) const {
    LowOrderTf m;
    m.kind = kind;
    m.gain = sign * std::exp(p[0]);
    if (kind == TfModelKind::FirstOrder) m.t_s = std::exp(p[1]);
    if (kind == TfModelKind::SecondOrder) {
      m.wn_radps = std::exp(p[1]);
      m.zeta = std::exp(p[2]);
    }
    if (kind == TfModelKind::SecondOrderZero) {
      m.t_theta2_s = std::exp(p[1]);
      m.wn_radps = std::exp(p[2]);
      m.zeta = std::exp(p[3]);
    }
    if (delay) m.delay_s = std::max(0.0, p[size() - 1]);
    return m;
  }
};

Eigen::VectorXd residuals(const std::vector<Point>& pts, const LowOrderTf& m, double wp) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(2 * pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::complex<double> ratio = m.eval(pts[i].w_radps) / pts[i].h;
    const double sw = std::sqrt(pts[i].weight);
    r[static_cast<Eigen::Index>(2 * i)] = sw * 20.0 * std::log10(std::abs(ratio));
    r[static_cast<Eigen::Index>(2 * i + 1)] = sw * std::sqrt(wp) * std::arg(ratio) * kRadToDeg;
  }
  return r;
}

double cost_of(const Eigen::VectorXd& r, std::size_t n) {
  return 20.0 / static_cast<double>(n) * r.squaredNorm();
}

struct LmResult {
  Eigen::VectorXd p;
  double cost;
  int iterations;
};

LmResult levenberg_marquardt(const std::vector<Point>& pts, const Layout& layout,
                             Eigen::VectorXd p, const FitOptions& o) {
  auto res = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd qq = q;
    if (layout.delay) qq[layout.size() - 1] = std::max(0.0, qq[layout.size() - 1]);
    return residuals(pts, layout.model(qq), o.phase_weight);
  };
  Eigen::VectorXd r = res(p);
  double lambda = 1e-3;
  int it = 0;
  for (; it < o.max_iterations; ++it) {
    // Forward-difference Jacobian: residuals are cheap (a few dozen points).
    Eigen::MatrixXd jac(r.size(), p.size());
    for (Eigen::Index j = 0; j < p.size(); ++j) {
      Eigen::VectorXd q = p;
      const double h = 1e-7 * std::max(1.0, std::abs(p[j]));
      q[j] += h;
      jac.col(j) = (res(q) - r) / h;
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 20 && !improved; ++tries) {
      Eigen::MatrixXd damped = jtj;
      damped.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd step = damped.ldlt().solve(-g);
      Eigen::VectorXd q = p + step;
      if (layout.delay) q[layout.size() - 1] = std::max(0.0, q[layout.size() - 1]);
      const Eigen::VectorXd rq = res(q);
      if (rq.allFinite() && rq.squaredNorm() < r.squaredNorm()) {
        const double gain = r.squaredNorm() - rq.squaredNorm();
        p = q;
        r = rq;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        if (gain <= 1e-14 * std::max(1.0, r.squaredNorm()) || step.norm() < 1e-12) {
          return {p, cost_of(r, pts.size()), it + 1};
        }
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;  // no downhill step at any damping: a minimum
  }
  return {p, cost_of(r, pts.size()), it};
}

// Frequency where the (sign-corrected, unwrapped) phase first crosses target_deg.
double phase_crossing(const std::vector<Point>& pts, double sign, double target_deg) {
  std::vector<double> ph(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) ph[i] = std::arg(pts[i].h * sign) * kRadToDeg;
  ph = unwrap_deg(ph);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if ((ph[i - 1] - target_deg) * (ph[i] - target_deg) <= 0.0 && ph[i] != ph[i - 1]) {
      const double f = (target_deg - ph[i - 1]) / (ph[i] - ph[i - 1]);
      return std::exp(std::log(pts[i - 1].w_radps) +
                      f * (std::log(pts[i].w_radps) - std::log(pts[i - 1].w_radps)));
    }
  }
  return std::sqrt(pts.front().w_radps * pts.back().w_radps);  // no crossing: mid band
}

double magnitude_at(const std::vector<Point>& pts, double w) {
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].w_radps >= w) {
      const double f = (w - pts[i - 1].w_radps) / (pts[i].w_radps - pts[i - 1].w_radps);
      return std::abs(pts[i - 1].h) * (1.0 - f) + std::abs(pts[i].h) * f;
    }
  }
  return std::abs(pts.back().h);
}

}  // namespace

std::string_view to_string(TfModelKind kind) {
  switch (kind) {
    case TfModelKind::Gain: return "gain";
    case TfModelKind::FirstOrder: return "first_order";
    case TfModelKind::SecondOrder: return "second_order";
    case TfModelKind::SecondOrderZero: return "second_order_zero";
  }
  return "?";
}

TfModelKind parse_tf_model_kind(std::string_view t) {
  if (t == "gain" || t == "0") return TfModelKind::Gain;
  if (t == "first" || t == "first_order" || t == "1") return TfModelKind::FirstOrder;
  if (t == "second" || t == "second_order" || t == "2") return TfModelKind::SecondOrder;
  if (t == "second_zero" || t == "second_order_zero" || t == "pitch") {
    return TfModelKind::SecondOrderZero;
  }
  throw InputError(SourcePlace{}, "transfer-function model",
                   "gain, first, second or second_zero (K (s + 1/T_theta2) / (s^2 + 2 zeta wn s + wn^2))",
                   std::string(t));
}

std::complex<double> LowOrderTf::eval(double w) const {
  const std::complex<double> s(0.0, w);
  std::complex<double> h = gain;
  if (kind == TfModelKind::FirstOrder) h /= (t_s * s + 1.0);
  if (kind == TfModelKind::SecondOrder) {
    h *= wn_radps * wn_radps / (s * s + 2.0 * zeta * wn_radps * s + wn_radps * wn_radps);
  }
  if (kind == TfModelKind::SecondOrderZero) {
    h *= (s + 1.0 / t_theta2_s) / (s * s + 2.0 * zeta * wn_radps * s + wn_radps * wn_radps);
  }
  return h * std::exp(-s * delay_s);
}

std::vector<double> LowOrderTf::numerator() const {
  if (kind == TfModelKind::SecondOrder) return {gain * wn_radps * wn_radps};
  if (kind == TfModelKind::SecondOrderZero) return {gain, gain / t_theta2_s};
  return {gain};
}

std::vector<double> LowOrderTf::denominator() const {
  switch (kind) {
    case TfModelKind::Gain: return {1.0};
    case TfModelKind::FirstOrder: return {t_s, 1.0};
    case TfModelKind::SecondOrder:
    case TfModelKind::SecondOrderZero: return {1.0, 2.0 * zeta * wn_radps, wn_radps * wn_radps};
  }
  return {1.0};
}

double cifer_cost(const FrequencyResponse& response, const LowOrderTf& model,
                  const FitOptions& options) {
  const auto pts = select_points(response, options);
  if (pts.empty()) throw InputError(SourcePlace{}, "no frequency point passes the coherence test");
  return cost_of(residuals(pts, model, options.phase_weight), pts.size());
}

FitResult fit_transfer_function(const FrequencyResponse& response, const FitOptions& o) {
  const auto pts = select_points(response, o);
  Layout layout{o.kind, o.fit_delay, 1.0};
  if (pts.size() < static_cast<std::size_t>(layout.size() + 1)) {
    throw InputError(SourcePlace{}, "frequency points with coherence >= " +
                     fmt::format("{}", o.min_coherence),
                     fmt::format("at least {}", layout.size() + 1), std::to_string(pts.size()));
  }
  // Sign of K from the low-frequency phase (an inverted response starts near 180 deg).
  layout.sign = std::abs(std::arg(pts.front().h)) > std::numbers::pi / 2 ? -1.0 : 1.0;
  const double k0 = std::log(std::abs(pts.front().h));

  std::vector<Eigen::VectorXd> starts;
  auto push = [&](std::initializer_list<double> shape) {
    Eigen::VectorXd p(layout.size());
    Eigen::Index i = 0;
    p[i++] = k0;
    for (double v : shape) p[i++] = v;
    if (layout.delay) p[i] = 0.0;
    starts.push_back(p);
  };
  if (o.kind == TfModelKind::Gain) {
    push({});
  } else if (o.kind == TfModelKind::FirstOrder) {
    const double t0 = 1.0 / phase_crossing(pts, layout.sign, -45.0);
    for (double f : {1.0, 0.3, 3.0}) push({std::log(t0 * f)});
  } else if (o.kind == TfModelKind::SecondOrderZero) {
    // The zero lifts the phase by up to 90 deg, so the -90 deg crossing no
    // longer marks wn; a grid over the band's middle decade covers it, and
    // K starts where the low-frequency gain K / (T_theta2 wn^2) matches.
    const double wmid = std::sqrt(pts.front().w_radps * pts.back().w_radps);
    for (double fw : {0.3, 1.0, 3.0}) {
      for (double z : {0.3, 0.8}) {
        for (double fzero : {0.2, 1.0}) {
          const double wn0 = wmid * fw;
          const double t2 = 1.0 / (wn0 * fzero);
          Eigen::VectorXd p(layout.size());
          p[0] = k0 + std::log(t2 * wn0 * wn0);
          p[1] = std::log(t2);
          p[2] = std::log(wn0);
          p[3] = std::log(z);
          if (layout.delay) p[4] = 0.0;
          starts.push_back(p);
        }
      }
    }
  } else {
    const double wn0 = phase_crossing(pts, layout.sign, -90.0);
    const double zeta0 = std::clamp(std::exp(k0) / (2.0 * magnitude_at(pts, wn0)), 0.05, 2.0);
    push({std::log(wn0), std::log(zeta0)});
    for (double fw : {0.5, 1.0, 2.0}) {
      for (double z : {0.2, 0.7, 1.5}) push({std::log(wn0 * fw), std::log(z)});
    }
  }
  LmResult best{starts.front(), std::numeric_limits<double>::infinity(), 0};
  for (const auto& p0 : starts) {
    LmResult r = levenberg_marquardt(pts, layout, p0, o);
    if (r.cost < best.cost) best = r;
  }
  FitResult out;
  out.model = layout.model(best.p);
  out.cost = best.cost;
  out.points = pts.size();
  out.band_lo_radps = pts.front().w_radps;
  out.band_hi_radps = pts.back().w_radps;
  out.iterations = best.iterations;
  return out;
}

}  // namespace pheagle::analysis
