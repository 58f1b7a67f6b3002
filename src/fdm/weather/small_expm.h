#pragma once
// Matrix exponential of a small matrix (at most 8 x 8) without heap
// allocation: scaling and squaring with a Taylor series (Moler and Van Loan,
// "Nineteen dubious ways to compute the exponential of a matrix", method 3).
// The matrix is scaled by 2^-k until its 1-norm is below 1/2, where 18 terms
// leave a truncation error below 1e-22 relative; then squared k times.
// Used once per flight condition to discretize shaping filters, never per step.
#include <Eigen/Core>
#include <cmath>

namespace pheagle::weather {

inline constexpr int kMaxExpmSize = 8;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxExpmSize, kMaxExpmSize>;

inline SmallMatrix small_expm(const SmallMatrix& m) {
  const double norm = m.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  double scale = 1.0;
  while (norm * scale > 0.5) {
    scale *= 0.5;
    ++squarings;
  }
  const SmallMatrix a = m * scale;
  SmallMatrix result = SmallMatrix::Identity(m.rows(), m.cols());
  SmallMatrix term = SmallMatrix::Identity(m.rows(), m.cols());
  for (int k = 1; k <= 18; ++k) {
    term = (term * a) / static_cast<double>(k);
    result += term;
  }
  for (int i = 0; i < squarings; ++i) result = result * result;
  return result;
}

}  // namespace pheagle::weather
