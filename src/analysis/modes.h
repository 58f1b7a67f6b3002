#pragma once
// Dynamic modes of a linear airframe model x' = A x: the eigenvalues of A named
// as the classical aircraft modes (short period, phugoid, roll, spiral, dutch
// roll) with their characteristics.
//
// Characteristics of a root lambda = sigma +- j wd (Nelson, ch. 4-5):
//   wn = |lambda|, zeta = -sigma / wn, period = 2 pi / wd,
//   time constant tau = 1 / |sigma|, t_half = ln 2 / -sigma (stable),
//   t_double = ln 2 / sigma (unstable).
// A mode may also be a pair of real roots (an overdamped short period, a
// phugoid split by a high static margin, a dutch roll split at high alpha):
// then wn = sqrt(l1 l2) and zeta = -(l1 + l2) / (2 wn) >= 1 describe the
// quadratic, and tau / t_half / t_double come from the slowest root.
// Quantities that do not apply are NaN (JSON writes them as null).
#include <complex>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace pheagle::analysis {

enum class ModeKind {
  ShortPeriod,
  Phugoid,
  Roll,
  Spiral,
  DutchRoll,
  RollSpiral,  // roll and spiral coalesced into an oscillation (8785C 3.3.1.4)
  Integrator,  // a zero root: heading, position, altitude states
  Other,       // any further root (actuators, engine, control system)
};
std::string_view to_string(ModeKind kind);

struct Mode {
  ModeKind kind = ModeKind::Other;
  // One real root, a complex pair (the root with Im > 0 first), or a real pair.
  std::vector<std::complex<double>> roots;
  bool oscillatory = false;  // a complex-conjugate pair
  double wn_radps = 0.0;     // natural frequency (NaN for a single real root)
  double zeta = 0.0;         // damping ratio (NaN for a single real root)
  double wd_radps = 0.0;     // damped frequency, 0 when not oscillatory
  double tau_s = 0.0;        // time constant 1/|sigma| of the slowest root
  double period_s = 0.0;     // 2 pi / wd, NaN when not oscillatory
  double t_half_s = 0.0;     // time to half amplitude, NaN when unstable
  double t_double_s = 0.0;   // time to double amplitude, NaN when stable
  bool stable = true;        // every root has Re < 0 (zero roots count as stable)
};

struct ModeSet {
  std::vector<Mode> modes;
  // The first mode of this kind, if any.
  const Mode* find(ModeKind kind) const;
};

// Characteristics of one real root or one complex pair (give the root with
// Im >= 0) or of a real pair.
Mode describe_roots(ModeKind kind, const std::vector<std::complex<double>>& roots);

// Eigenvalues of a square matrix, complex pairs made exactly conjugate.
std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& a);

// Longitudinal A (e.g. [u w q theta] or [u alpha theta q]). Four non-zero roots:
// two complex pairs -> the faster is the short period; one pair and two reals ->
// the real pair is the short period when sqrt(|l1 l2|) exceeds the pair's wn,
// otherwise it is the phugoid; four reals -> the two fastest are the short period.
// Zero roots (altitude, range states) are Integrator. Bad input (not square,
// empty, not finite) throws InputError.
ModeSet longitudinal_modes(const Eigen::MatrixXd& a);

// Lateral-directional A (e.g. [beta p r phi] or [beta phi p psi r]). Fastest real
// root = roll, slowest real root = spiral, the complex pair = dutch roll; with
// four reals the middle two are a (real) dutch roll; with two pairs the less
// damped is the dutch roll and the other the coupled roll-spiral.
ModeSet lateral_modes(const Eigen::MatrixXd& a);

// Which states of a full (e.g. 12-state 6-DOF) A are longitudinal and which are
// lateral-directional (0-based indices; the rest, such as N, E, psi, are
// ignored). Roots are ranked by the longitudinal share of |v|^2 of their
// eigenvector; the most longitudinal fill the longitudinal set up to its
// number of states, the rest are lateral; then each set is named with the
// rules above. For a symmetric trim the split is exact; in a turn (coupled)
// the count keeps the spiral lateral.
struct StateSplit {
  std::vector<int> longitudinal;
  std::vector<int> lateral;
  // Optional, one per state of A: multiplies the state's eigenvector
  // component before the shares are taken, so states in different units
  // compare (1/V0 on u, v, w in ft/s makes them angles like alpha and beta).
  std::vector<double> weight = {};
};
struct FullModes {
  ModeSet longitudinal;
  ModeSet lateral;
};
FullModes classify_modes(const Eigen::MatrixXd& a, const StateSplit& split);

}  // namespace pheagle::analysis
