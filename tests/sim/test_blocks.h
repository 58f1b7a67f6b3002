#pragma once
// Tiny blocks for framework tests, so the framework is tested without any
// flight model: each has an analytic solution.
#include <cmath>
#include <memory>

#include "sim/block.h"

namespace pheagle::testing {

// xdot = -a x + b u, y = x (state output), optional input u.
class FirstOrder : public Block {
 public:
  FirstOrder(std::string name, double a, double x0, double b = 0)
      : Block("first_order", std::move(name)), b_(b), x0_(x0) {
    u_ = declare_input("u", 1, "", false, "forcing", true);
    y_ = declare_output("y", 1, "", false, "state");
    declare_continuous_state("x", "");
    a_ = declare_param("a", a, "1/s", true, "decay rate");
  }
  void initialize(const BlockContext&, double* x, double*) const override { x[0] = x0_; }
  void calc_state_outputs(const BlockContext& c) const override { c.out(y_)[0] = c.x()[0]; }
  void calc_derivatives(const BlockContext& c, double* xdot) const override {
    xdot[0] = -c.param(a_) * c.x()[0] + b_ * c.in(u_)[0];
  }

 private:
  double b_, x0_;
  InputPort u_;
  OutputPort y_;
  Param a_;
};

// Harmonic oscillator x'' = -w^2 x: states (x, v), output x.
class Oscillator : public Block {
 public:
  Oscillator(std::string name, double w) : Block("oscillator", std::move(name)), w_(w) {
    x_ = declare_output("x", 1, "ft", false, "position");
    declare_continuous_state("x_ft", "ft");
    declare_continuous_state("v_fps", "ft/s");
  }
  void initialize(const BlockContext&, double* x, double*) const override {
    x[0] = 1;
    x[1] = 0;
  }
  void calc_state_outputs(const BlockContext& c) const override { c.out(x_)[0] = c.x()[0]; }
  void calc_derivatives(const BlockContext& c, double* xdot) const override {
    xdot[0] = c.x()[1];
    xdot[1] = -w_ * w_ * c.x()[0];
  }

 private:
  double w_;
  OutputPort x_;
};

// y = k u (direct feedthrough), no state.
class TestGain : public Block {
 public:
  TestGain(std::string name, double k, std::string unit = "")
      : Block("test_gain", std::move(name)) {
    u_ = declare_input("u", 1, unit, true, "input");
    y_ = declare_output("y", 1, unit, true, "k u");
    k_ = declare_param("k", k, "", true, "gain");
    declare_param("fixed", 0.0, "", false, "not tunable");
  }
  void calc_direct_outputs(const BlockContext& c) const override { c.out(y_)[0] = c.param(k_) * c.in(u_)[0]; }

 private:
  InputPort u_;
  OutputPort y_;
  Param k_;
};

// A source of t (state output), unit configurable; size configurable.
class Clock : public Block {
 public:
  explicit Clock(std::string name, std::string unit = "s", int size = 1)
      : Block("clock", std::move(name)), size_(size) {
    t_ = declare_output("t", size, std::move(unit), false, "time");
  }
  void calc_state_outputs(const BlockContext& c) const override {
    for (int i = 0; i < size_; ++i) c.out(t_)[i] = c.t_s() + i;
  }

 private:
  int size_;
  OutputPort t_;
};

// Unit delay on a discrete state: y = xd, xd+ = u.
class Delay : public Block {
 public:
  explicit Delay(std::string name, int every = 1) : Block("delay", std::move(name)) {
    set_update_every(every);
    u_ = declare_input("u", 1, "", false, "input");
    y_ = declare_output("y", 1, "", false, "u one step ago");
    declare_discrete_state("held", "");
  }
  void calc_state_outputs(const BlockContext& c) const override { c.out(y_)[0] = c.xd()[0]; }
  void calc_update(const BlockContext& c, double* xd_next) const override { xd_next[0] = c.in(u_)[0]; }

 private:
  InputPort u_;
  OutputPort y_;
};

// Two independent paths through one block: y1 = u1 (direct), y2 = u2
// (direct), each output reading its own input only (declared per pair).
class TwoPaths : public Block {
 public:
  explicit TwoPaths(std::string name, bool declare_pairs = true) : Block("two_paths", std::move(name)) {
    u1_ = declare_input("u1", 1, "", true, "first input");
    u2_ = declare_input("u2", 1, "", true, "second input");
    y1_ = declare_output("y1", 1, "", true, "u1");
    y2_ = declare_output("y2", 1, "", true, "u2");
    if (declare_pairs) {
      set_feedthrough(y1_, {u1_});
      set_feedthrough(y2_, {u2_});
    }
  }
  void calc_direct_outputs(const BlockContext& c) const override {
    c.out(y1_)[0] = c.in(u1_)[0];
    c.out(y2_)[0] = c.in(u2_)[0];
  }

 private:
  InputPort u1_, u2_;
  OutputPort y1_, y2_;
};

// x' = sigma * w (a random walk): the white noise w ~ N(0, 1) is drawn in
// the discrete update and held for the step, so the run depends on the
// context's random stream (snapshots must carry it).
class RandomWalk : public Block {
 public:
  RandomWalk(std::string name, double sigma) : Block("random_walk", std::move(name)), sigma_(sigma) {
    y_ = declare_output("y", 1, "", false, "the walk");
    declare_continuous_state("x", "");
    declare_discrete_state("w", "");
    noise_ = declare_random_stream();
  }
  void calc_state_outputs(const BlockContext& c) const override { c.out(y_)[0] = c.x()[0]; }
  void calc_derivatives(const BlockContext& c, double* xdot) const override { xdot[0] = sigma_ * c.xd()[0]; }
  void calc_update(const BlockContext& c, double* xd_next) const override { xd_next[0] = c.random(noise_).normal(); }

 private:
  double sigma_;
  OutputPort y_;
  RandomStreamSlot noise_;
};

}  // namespace pheagle::testing
