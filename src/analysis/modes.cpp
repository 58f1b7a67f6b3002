#include "analysis/modes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "sim/input_error.h"

namespace pheagle::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using Roots = std::vector<std::complex<double>>;

// A real root or a complex pair: the unit the naming rules work with.
struct Unit {
  Roots roots;
  bool pair = false;
  double mag() const { return std::abs(roots.front()); }
};

void check_square(const Eigen::MatrixXd& a, const char* what) {
  if (a.rows() == 0 || a.rows() != a.cols()) {
    throw InputError(SourcePlace{}, what, "a non-empty square matrix",
                     fmt::format("{} x {}", a.rows(), a.cols()));
  }
  if (!a.allFinite()) throw InputError(SourcePlace{}, what, "finite entries", "NaN or inf");
}

// Roots smaller than this are the zero roots of pure integrators (heading,
// position): they stay zero up to round-off of the largest entries.
double zero_tolerance(const Roots& roots) {
  double biggest = 1.0;
  for (const auto& r : roots) biggest = std::max(biggest, std::abs(r));
  return 1e-9 * biggest;
}

std::vector<Unit> units_of(const Roots& roots) {
  std::vector<Unit> units;
  for (const auto& r : roots) {
    if (r.imag() > 0.0) {
      units.push_back({{r, std::conj(r)}, true});
    } else if (r.imag() == 0.0) {
      units.push_back({{r}, false});
    }  // Im < 0: the conjugate of a pair already taken
  }
  return units;
}

Mode make(ModeKind kind, const Roots& roots) { return describe_roots(kind, roots); }

Roots join(const Unit& a, const Unit& b) {
  Roots r = a.roots;
  r.insert(r.end(), b.roots.begin(), b.roots.end());
  return r;
}

// Splits units into integrators (zero roots), pairs and reals; reals fastest first.
struct Sorted {
  std::vector<Unit> integrators, pairs, reals;
};
Sorted sort_units(const Roots& roots) {
  Sorted s;
  const double tol = zero_tolerance(roots);
  for (auto& u : units_of(roots)) {
    if (u.mag() <= tol) {
      s.integrators.push_back(u);
    } else if (u.pair) {
      s.pairs.push_back(u);
    } else {
      s.reals.push_back(u);
    }
  }
  auto faster = [](const Unit& x, const Unit& y) { return x.mag() > y.mag(); };
  std::sort(s.pairs.begin(), s.pairs.end(), faster);
  std::sort(s.reals.begin(), s.reals.end(), faster);
  return s;
}

void append_rest(ModeSet& set, const std::vector<Unit>& units, ModeKind kind) {
  for (const auto& u : units) set.modes.push_back(make(kind, u.roots));
}

ModeSet name_longitudinal(const Roots& roots) {
  Sorted s = sort_units(roots);
  ModeSet set;
  std::vector<Unit> others;
  const size_t n = 2 * s.pairs.size() + s.reals.size();
  if (n == 4 && s.pairs.size() == 2) {
    set.modes.push_back(make(ModeKind::ShortPeriod, s.pairs[0].roots));
    set.modes.push_back(make(ModeKind::Phugoid, s.pairs[1].roots));
  } else if (n == 4 && s.pairs.size() == 1) {
    // The real pair is whichever quadratic is faster: compare its wn with the pair's.
    const double wn_real = std::sqrt(s.reals[0].mag() * s.reals[1].mag());
    Roots real_pair = join(s.reals[0], s.reals[1]);
    if (wn_real > s.pairs[0].mag()) {
      set.modes.push_back(make(ModeKind::ShortPeriod, real_pair));
      set.modes.push_back(make(ModeKind::Phugoid, s.pairs[0].roots));
    } else {
      set.modes.push_back(make(ModeKind::ShortPeriod, s.pairs[0].roots));
      set.modes.push_back(make(ModeKind::Phugoid, real_pair));
    }
  } else if (n == 4) {
    set.modes.push_back(make(ModeKind::ShortPeriod, join(s.reals[0], s.reals[1])));
    set.modes.push_back(make(ModeKind::Phugoid, join(s.reals[2], s.reals[3])));
  } else if (n == 2 && s.reals.size() == 2) {
    // Short-period approximation ([alpha q]) with an overdamped short period.
    set.modes.push_back(make(ModeKind::ShortPeriod, join(s.reals[0], s.reals[1])));
  } else {
    // Other sizes (short-period approximation, augmented models): the fastest
    // pair is the short period, the slowest of two or more the phugoid.
    for (size_t i = 0; i < s.pairs.size(); ++i) {
      ModeKind kind = i == 0                                          ? ModeKind::ShortPeriod
                      : (i + 1 == s.pairs.size() && s.pairs.size() > 1) ? ModeKind::Phugoid
                                                                        : ModeKind::Other;
      set.modes.push_back(make(kind, s.pairs[i].roots));
    }
    others = s.reals;
  }
  append_rest(set, others, ModeKind::Other);
  append_rest(set, s.integrators, ModeKind::Integrator);
  return set;
}

ModeSet name_lateral(const Roots& roots) {
  Sorted s = sort_units(roots);
  ModeSet set;
  std::vector<Unit> others;
  std::vector<Unit> reals = s.reals;
  std::vector<Unit> pairs = s.pairs;
  // Roll: fastest real root; spiral: slowest real root.
  if (pairs.empty() && reals.size() == 4) {
    set.modes.push_back(make(ModeKind::Roll, reals[0].roots));
    set.modes.push_back(make(ModeKind::Spiral, reals[3].roots));
    set.modes.push_back(make(ModeKind::DutchRoll, join(reals[1], reals[2])));
    reals.clear();
  } else {
    if (!reals.empty()) {
      set.modes.push_back(make(ModeKind::Roll, reals.front().roots));
      if (reals.size() >= 2) set.modes.push_back(make(ModeKind::Spiral, reals.back().roots));
      others.insert(others.end(), reals.begin() + 1,
                    reals.size() >= 2 ? reals.end() - 1 : reals.begin() + 1);
    }
    if (!pairs.empty()) {
      // The dutch roll is the least damped pair.
      auto zeta = [](const Unit& u) { return -u.roots[0].real() / u.mag(); };
      auto dr = std::min_element(pairs.begin(), pairs.end(),
                                 [&](const Unit& x, const Unit& y) { return zeta(x) < zeta(y); });
      set.modes.push_back(make(ModeKind::DutchRoll, dr->roots));
      pairs.erase(dr);
      if (!pairs.empty() && reals.empty()) {
        set.modes.push_back(make(ModeKind::RollSpiral, pairs.front().roots));
        pairs.erase(pairs.begin());
      }
      others.insert(others.end(), pairs.begin(), pairs.end());
    }
  }
  append_rest(set, others, ModeKind::Other);
  append_rest(set, s.integrators, ModeKind::Integrator);
  return set;
}

}  // namespace

std::string_view to_string(ModeKind kind) {
  switch (kind) {
    case ModeKind::ShortPeriod: return "short_period";
    case ModeKind::Phugoid: return "phugoid";
    case ModeKind::Roll: return "roll";
    case ModeKind::Spiral: return "spiral";
    case ModeKind::DutchRoll: return "dutch_roll";
    case ModeKind::RollSpiral: return "roll_spiral";
    case ModeKind::Integrator: return "integrator";
    case ModeKind::Other: return "other";
  }
  return "other";
}

const Mode* ModeSet::find(ModeKind kind) const {
  for (const auto& m : modes) {
    if (m.kind == kind) return &m;
  }
  return nullptr;
}

Mode describe_roots(ModeKind kind, const std::vector<std::complex<double>>& roots) {
  PHEAGLE_ASSERT(roots.size() == 1 || roots.size() == 2);
  Mode m;
  m.kind = kind;
  m.roots = roots;
  const double ln2 = std::numbers::ln2;
  const bool complex_pair = roots.size() == 2 && roots[0].imag() != 0.0;
  if (complex_pair) {
    if (m.roots[0].imag() < 0.0) std::swap(m.roots[0], m.roots[1]);
    const double sigma = roots[0].real();
    m.oscillatory = true;
    m.wn_radps = std::abs(roots[0]);
    m.zeta = -sigma / m.wn_radps;
    m.wd_radps = std::abs(roots[0].imag());
    m.period_s = 2.0 * std::numbers::pi / m.wd_radps;
    m.tau_s = sigma == 0.0 ? kInf : 1.0 / std::abs(sigma);
    m.t_half_s = sigma < 0.0 ? ln2 / -sigma : kNaN;
    m.t_double_s = sigma > 0.0 ? ln2 / sigma : kNaN;
    m.stable = sigma <= 0.0;
    return m;
  }
  // One real root, or a real pair (slowest root first in the description).
  double slowest = roots[0].real();
  double most_unstable = roots[0].real();
  for (const auto& r : roots) {
    if (std::abs(r.real()) < std::abs(slowest)) slowest = r.real();
    most_unstable = std::max(most_unstable, r.real());
  }
  m.period_s = kNaN;
  m.tau_s = slowest == 0.0 ? kInf : 1.0 / std::abs(slowest);
  m.stable = most_unstable <= 0.0;
  m.t_half_s = m.stable && slowest < 0.0 ? ln2 / -slowest : kNaN;
  m.t_double_s = most_unstable > 0.0 ? ln2 / most_unstable : kNaN;
  if (roots.size() == 2) {
    const double product = roots[0].real() * roots[1].real();
    m.wn_radps = product > 0.0 ? std::sqrt(product) : kNaN;
    m.zeta = product > 0.0 ? -(roots[0].real() + roots[1].real()) / (2.0 * m.wn_radps) : kNaN;
  } else {
    m.wn_radps = kNaN;
    m.zeta = kNaN;
  }
  return m;
}

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& a) {
  check_square(a, "state matrix A");
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  if (solver.info() != Eigen::Success) {
    throw InputError(SourcePlace{}, "eigenvalues of A did not converge");
  }
  Roots out;
  const Eigen::VectorXcd ev = solver.eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    std::complex<double> r = ev[i];
    // Real roots come back with round-off imaginary parts; pairs as near-conjugates.
    if (std::abs(r.imag()) <= 1e-12 * std::max(1.0, std::abs(r))) r = {r.real(), 0.0};
    out.push_back(r);
  }
  return out;
}

ModeSet longitudinal_modes(const Eigen::MatrixXd& a) { return name_longitudinal(eigenvalues(a)); }

ModeSet lateral_modes(const Eigen::MatrixXd& a) { return name_lateral(eigenvalues(a)); }

FullModes classify_modes(const Eigen::MatrixXd& a, const StateSplit& split) {
  check_square(a, "state matrix A");
  std::vector<int> owner(static_cast<size_t>(a.rows()), -1);  // 0 long, 1 lat
  auto mark = [&](const std::vector<int>& idx, int who, const char* name) {
    for (int i : idx) {
      if (i < 0 || i >= a.rows()) {
        throw InputError(SourcePlace{}, fmt::format("{} state index", name),
                         fmt::format("0..{}", a.rows() - 1), std::to_string(i));
      }
      if (owner[static_cast<size_t>(i)] != -1) {
        throw InputError(SourcePlace{}, fmt::format("{} state index", name),
                         "an index used by only one set", std::to_string(i));
      }
      owner[static_cast<size_t>(i)] = who;
    }
  };
  if (!split.weight.empty() && split.weight.size() != static_cast<size_t>(a.rows())) {
    throw InputError(SourcePlace{}, "state weights", fmt::format("{} (one per state)", a.rows()),
                     std::to_string(split.weight.size()));
  }
  mark(split.longitudinal, 0, "longitudinal");
  mark(split.lateral, 1, "lateral");

  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, true);
  if (solver.info() != Eigen::Success) {
    throw InputError(SourcePlace{}, "eigenvalues of A did not converge");
  }
  // Each root (a pair as one unit) with the longitudinal fraction of its
  // eigenvector. A set gets as many roots as it has states: in a turn the
  // spiral's eigenvector leans on theta and q (the bank couples heading into
  // pitch attitude) and on u, w in ft/s, so a "larger share" rule gave it to
  // the longitudinal set, where it showed as "other". Weighted shares
  // (StateSplit::weight: velocities as angles) ranked, and the count, keep
  // 4 + 4 roots for 4 + 4 states.
  struct Owned {
    Roots roots;
    double lon_fraction;
  };
  std::vector<Owned> units;
  const Eigen::VectorXcd ev = solver.eigenvalues();
  const Eigen::MatrixXcd vec = solver.eigenvectors();
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    std::complex<double> r = ev[k];
    if (std::abs(r.imag()) <= 1e-12 * std::max(1.0, std::abs(r))) r = {r.real(), 0.0};
    if (r.imag() < 0.0) continue;  // the conjugate travels with its pair
    double share[2] = {0.0, 0.0};
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const int who = owner[static_cast<size_t>(i)];
      const double w = split.weight.empty() ? 1.0 : split.weight[static_cast<size_t>(i)];
      if (who >= 0) share[who] += std::norm(w * vec(i, k));
    }
    // Roots that live only in ignored states (N, E, psi integrators) are dropped.
    if (std::max(share[0], share[1]) < 1e-12) continue;
    Roots roots{r};
    if (r.imag() > 0.0) roots.push_back(std::conj(r));
    units.push_back({roots, share[0] / (share[0] + share[1])});
  }
  std::stable_sort(units.begin(), units.end(),
                   [](const Owned& x, const Owned& y) { return x.lon_fraction > y.lon_fraction; });
  const std::size_t n_lon = split.longitudinal.size();
  Roots lon, lat;
  for (const Owned& u : units) {
    const bool fits = lon.size() + u.roots.size() <= n_lon;
    // Past the count, only a root that is clearly longitudinal still goes there.
    Roots& to = (fits && u.lon_fraction > 0.05) || u.lon_fraction > 0.95 ? lon : lat;
    to.insert(to.end(), u.roots.begin(), u.roots.end());
  }
  return {name_longitudinal(lon), name_lateral(lat)};
}

}  // namespace pheagle::analysis
