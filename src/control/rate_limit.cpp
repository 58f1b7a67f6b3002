#include "control/rate_limit.h"

#include "control/control_params.h"

namespace pheagle {

RateLimitBlock::RateLimitBlock(std::string name, double rising, double falling,
                               std::vector<double> initial, const std::string& unit)
    : Block("rate_limit", std::move(name)), n_(static_cast<int>(initial.size())) {
  PHEAGLE_ASSERT(n_ >= 1);
  const std::string rate_unit = rate_unit_of(unit);
  u_ = declare_input("u", n_, unit, true, "commanded value");
  y_ = declare_output("y", n_, unit, true, "rate-limited value");
  for (int i = 0; i < n_; ++i)
    declare_discrete_state(element_name("y_prev", i, n_), unit);
  rising_ = declare_param("rising", rising, rate_unit, true, "largest increase per second (> 0)");
  falling_ = declare_param("falling", falling, rate_unit, true, "largest decrease per second (> 0)");
  initial_ = declare_param("initial", std::move(initial), unit, false, "output before the first sample");
  step_ = declare_cache(2);
}

void RateLimitBlock::prepare(double base_dt_s) { h_ = base_dt_s * update_every(); }

// A live change to a negative rate would let the bounds cross; magnitudes keep
// the limiter well defined (a hook may not reject it).
void RateLimitBlock::on_params_changed(const BlockContext& c) const {
  double* rising = c.param_data(rising_);
  double* falling = c.param_data(falling_);
  *rising = std::abs(*rising);
  *falling = std::abs(*falling);
  c.cache(step_)[0] = *rising * h_;
  c.cache(step_)[1] = *falling * h_;
}

void RateLimitBlock::initialize(const BlockContext& c, double*, double* xd) const {
  std::copy(c.params(initial_), c.params(initial_) + n_, xd);
}

void RateLimitBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  double* y = c.out(y_);
  const double* s = c.cache(step_);
  for (int i = 0; i < n_; ++i) y[i] = rate_limit_step(u[i], c.xd()[i], s[0], s[1]);
}

// Recomputed from the input rather than copied from the output: the update
// then depends only on the major evaluation's inputs, whatever ran since.
void RateLimitBlock::calc_update(const BlockContext& c, double* xd_next) const {
  const double* u = c.in(u_);
  const double* s = c.cache(step_);
  for (int i = 0; i < n_; ++i) xd_next[i] = rate_limit_step(u[i], c.xd()[i], s[0], s[1]);
}

BlockType rate_limit_block_type() {
  return BlockType{
      "rate_limit", "control", "limits the output's rate of change (discrete, exact per step)",
      "y_n = clamp(u_n, y_{n-1} - falling h, y_{n-1} + rising h), h = sample period",
      "rate = \"60 deg/s\"\nunit = \"rad\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        const std::string ru = rate_unit_of(unit);
        double rising = 0, falling = 0;
        if (p.has("rate")) {
          if (p.has("rising") || p.has("falling"))
            p.fail("rate", "either rate or rising/falling, not both", p.describe("rate"));
          rising = falling = read_positive(p, "rate", ru);
        } else {
          if (!p.has("rising") && !p.has("falling"))
            p.fail("rate", "a rate limit (rate, or rising and falling)", "nothing");
          rising = read_positive(p, "rising", ru);
          falling = read_positive(p, "falling", ru);
        }
        const int n = read_size(p);
        return std::make_unique<RateLimitBlock>(name, rising, falling,
                                                read_broadcast(p, "initial", n, 0.0, unit), unit);
      }};
}

}  // namespace pheagle
