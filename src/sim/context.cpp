#include "sim/context.h"

#include <algorithm>
#include <cstring>

#include "sim/input_error.h"

namespace pheagle {

namespace {
template <typename T>
void copy_same_size(std::vector<T>& to, const std::vector<T>& from) {
  PHEAGLE_ASSERT(to.size() == from.size());
  std::copy(from.begin(), from.end(), to.begin());
}
// Bitwise, so -0.0 vs 0.0 and NaN payloads count as different.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
}  // namespace

void Context::copy_run_from(const Context& o) {
  step_index = o.step_index;
  frozen = o.frozen;
  frozen_state = o.frozen_state;
  seed = o.seed;
  copy_same_size(x, o.x);
  copy_same_size(xd, o.xd);
  copy_same_size(xd_next, o.xd_next);
  copy_same_size(signals, o.signals);
  copy_same_size(params, o.params);
  copy_same_size(cache, o.cache);
  copy_same_size(random, o.random);
  copy_same_size(f, o.f);
  copy_same_size(f_prev, o.f_prev);
  history_valid = o.history_valid;
}

bool Context::same_run_as(const Context& o) const {
  return step_index == o.step_index && frozen == o.frozen && seed == o.seed && same_bits(x, o.x) &&
         same_bits(xd, o.xd) && same_bits(xd_next, o.xd_next) && same_bits(signals, o.signals) &&
         same_bits(params, o.params) && same_bits(cache, o.cache) && random == o.random &&
         same_bits(f, o.f) && same_bits(f_prev, o.f_prev) && history_valid == o.history_valid;
}

}  // namespace pheagle
