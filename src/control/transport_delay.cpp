#include "control/transport_delay.h"

#include <algorithm>
#include <cmath>

#include "control/control_params.h"

namespace pheagle {

DelayTap split_delay(double delay_s, double sample_s) {
  const double d = delay_s / sample_s;
  double whole = std::floor(d);
  double fraction = d - whole;
  if (fraction > 1.0 - 1e-9) {
    whole += 1.0;
    fraction = 0.0;
  } else if (fraction < 1e-9) {
    fraction = 0.0;
  }
  return DelayTap{static_cast<int>(whole), fraction};
}

// A delay of m whole samples reads u_{k-m} = past[m - 1]; m + f reads also
// past[m]: K = ceil(T / h) samples cover every delay up to T (at least one,
// so a zero delay still has a state to tune into).
int samples_for(double max_delay_s, double sample_s) {
  const DelayTap t = split_delay(max_delay_s, sample_s);
  return std::max(1, t.whole + (t.fraction > 0.0 ? 1 : 0));
}

TransportDelayBlock::TransportDelayBlock(std::string name, double delay_s, double max_delay_s,
                                         std::vector<double> initial, double dt_s,
                                         const std::string& unit)
    : Block("transport_delay", std::move(name)), max_delay_s_(max_delay_s),
      n_(static_cast<int>(initial.size())) {
  PHEAGLE_ASSERT(n_ >= 1 && dt_s > 0 && delay_s >= 0 && max_delay_s >= delay_s);
  samples_ = samples_for(max_delay_s_, dt_s);
  feedthrough_ = split_delay(delay_s, dt_s).whole == 0;
  u_ = declare_input("u", n_, unit, feedthrough_, "signal to delay");
  y_ = declare_output("y", n_, unit, feedthrough_, "u delayed by delay_s");
  for (int j = 0; j < samples_; ++j)
    for (int i = 0; i < n_; ++i)
      declare_discrete_state(element_name(indexed_name("u_past[", j, "]"), i, n_),
                             unit);
  delay_ = declare_param("delay_s", delay_s, "s", true, "the delay T");
  declare_param("max_delay_s", max_delay_s_, "s", false, "longest delay the buffer holds");
  initial_ = declare_param("initial", std::move(initial), unit, false, "output until the delay has elapsed");
  tap_ = declare_cache(2);
}

void TransportDelayBlock::prepare(double base_dt_s) {
  h_ = base_dt_s * update_every();
  // The buffer was sized for the loader's dt; a smaller base step would need more samples.
  PHEAGLE_ASSERT(samples_for(max_delay_s_, h_) <= samples_);
}

// Clamped, not rejected: a hook cannot throw, and the instructor's slider
// should stop at the ends. The clamped value is written back so a read of the
// parameter shows the delay actually flown.
void TransportDelayBlock::on_params_changed(const BlockContext& c) const {
  const double lowest = feedthrough_ ? 0.0 : h_;
  double* delay = c.param_data(delay_);
  *delay = std::clamp(*delay, lowest, max_delay_s_);
  DelayTap tap = split_delay(*delay, h_);
  if (!feedthrough_ && tap.whole == 0) tap = DelayTap{1, 0.0};  // rounding at h
  c.cache(tap_)[0] = tap.whole;
  c.cache(tap_)[1] = tap.fraction;
}

void TransportDelayBlock::initialize(const BlockContext& c, double*, double* xd) const {
  for (int j = 0; j < samples_; ++j) std::copy(c.params(initial_), c.params(initial_) + n_, xd + j * n_);
}

// Sample s back (s = 0: the current input `now`, s >= 1: past[s - 1]).
void TransportDelayBlock::compute(const BlockContext& c, const double* now, const double* past) const {
  double* y = c.out(y_);
  const int m = static_cast<int>(c.cache(tap_)[0]);
  const double f = c.cache(tap_)[1];
  const double* a = m == 0 ? now : past + (m - 1) * n_;
  if (f == 0.0) {
    std::copy(a, a + n_, y);
    return;
  }
  const double* b = past + m * n_;
  for (int i = 0; i < n_; ++i) y[i] = (1.0 - f) * a[i] + f * b[i];
}

void TransportDelayBlock::calc_state_outputs(const BlockContext& c) const {
  if (!feedthrough_) compute(c, nullptr, c.xd());
}

void TransportDelayBlock::calc_direct_outputs(const BlockContext& c) const {
  if (feedthrough_) compute(c, c.in(u_), c.xd());
}

void TransportDelayBlock::calc_update(const BlockContext& c, double* xd_next) const {
  const double* u = c.in(u_);
  std::copy(u, u + n_, xd_next);
  std::copy(c.xd(), c.xd() + (samples_ - 1) * n_, xd_next + n_);
}

BlockType transport_delay_block_type() {
  return BlockType{
      "transport_delay", "control",
      "pure time delay y(t) = u(t - T), exact at samples, tunable live up to max_delay_s",
      "y_k = (1 - f) u_{k-m} + f u_{k-m-1}, T = (m + f) h, h = sample period.\n"
      "Exact: at each sample the output is the input recorded T earlier (bit for bit when T\n"
      "is a whole number of samples); between samples it interpolates linearly (error at\n"
      "most h^2/8 max|u''|). Feedthrough only when delay_s < h at load.",
      "delay_s = \"120 ms\"\nmax_delay_s = 0.5\nunit = \"rad\"\n",
      [](const std::string& name, const Config& p, const LoadContext& load) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        const double delay = p.number("delay_s", "s");
        if (!(delay >= 0)) p.fail("delay_s", "a delay of zero or more seconds", p.describe("delay_s"));
        const double max_delay = p.number("max_delay_s", delay, "s");
        if (!(max_delay >= delay))
          p.fail("max_delay_s", "at least delay_s (" + p.describe("delay_s") + ")",
                 p.describe("max_delay_s"));
        // A buffer beyond ~8 MB per element is a typo (a delay in ms given as s).
        if (max_delay / load.dt_s > 1e6)
          p.fail("max_delay_s", "at most 1e6 base steps of delay", p.describe("max_delay_s"));
        const int n = read_size(p);
        return std::make_unique<TransportDelayBlock>(
            name, delay, max_delay, read_broadcast(p, "initial", n, 0.0, unit), load.dt_s, unit);
      }};
}

}  // namespace pheagle
