#pragma once
// One run: an immutable built diagram, a solver strategy and the run's own
// Context. Time is step_index * dt, so it never accumulates rounding (a step
// "at t = 1 s" happens at step 100 of dt 0.01 exactly).
//
// One step, from a state whose major evaluation is done:
//   1. observers read outputs at t_n (the caller, between steps)
//   2. discrete updates due at n compute x_d(n+1) from inputs at t_n
//   3. the solver integrates x from t_n to t_n+1 (f_n reused as RK4's k1)
//   4. discrete states due at n+1 commit; continuous states are projected
//   5. the major evaluation at t_n+1 refreshes outputs and f_n+1
// A non-finite value in any solver stage or in the result freezes the run:
// the whole step is undone (continuous and discrete states, derivative,
// solver history, random streams), the outputs are those of the last good
// state, and frozen() reports it (the executive then zeroes forces).
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/context.h"
#include "sim/diagram.h"
#include "sim/solver.h"

namespace pheagle {

class Simulation {
 public:
  Simulation(std::shared_ptr<const Diagram> diagram, SolverKind solver, std::uint64_t seed = 0);
  Simulation(std::unique_ptr<Diagram> diagram, SolverKind solver, std::uint64_t seed = 0)
      : Simulation(std::shared_ptr<const Diagram>(std::move(diagram)), solver, seed) {}

  // Initial states, t = 0, first major evaluation.
  void initialize();
  // One base step; false (and frozen) when a value went non-finite.
  bool step();
  // Steps until time_s() >= t_s (within half a step); false when frozen.
  bool run_until(double t_s);

  double time_s() const { return static_cast<double>(c_->step_index) * dt_s_; }
  long step_index() const { return c_->step_index; }
  double dt_s() const { return dt_s_; }
  bool frozen() const { return c_->frozen; }
  // What froze the run: "state 'aircraft.w_fps'" or "a non-finite derivative"
  // (in a solver stage or at the end of the step).
  std::string frozen_reason() const;
  SolverKind solver_kind() const { return solver_.kind(); }

  const Diagram& diagram() const { return *diagram_; }
  const std::shared_ptr<const Diagram>& shared_diagram() const { return diagram_; }
  Context& context() { return *c_; }
  const Context& context() const { return *c_; }

  // A signal of this run (its numbers stay where they are for the run's life).
  SignalRef signal(std::string_view name) const { return ref(diagram_->find_signal(name)); }
  SignalRef input(std::string_view name) const { return ref(diagram_->find_input(name)); }
  SignalRef signal_or_input(std::string_view name) const { return ref(diagram_->find_signal_or_input(name)); }
  SignalRef ref(const SignalSlot& s) const;
  std::span<double> x() { return c_->x; }
  std::span<const double> x() const { return c_->x; }
  std::span<double> xd() { return c_->xd; }
  // Derivative of the continuous state at the current major evaluation.
  const std::vector<double>& derivative() const { return c_->f; }

  // Live parameters of this run (between steps; see Diagram::set_param).
  void set_param(std::string_view block, std::string_view param, std::span<const double> values);
  std::span<const double> param(std::string_view block, std::string_view param) const {
    return diagram_->param(*c_, block, param);
  }
  void bind_host(const HostBindingSlot& slot, void* target) { c_->hosts[static_cast<size_t>(slot.index)] = target; }

  // A snapshot is a context: save() copies the run, restore() puts it back
  // (states, live parameters, AB2 history, random streams, time), and the
  // run continues bit for bit as if never interrupted.
  using State = Context;
  std::unique_ptr<Context> save() const;
  void restore(const Context& s);  // allocates nothing; then re-evaluates
  // After changing x() or parameters between steps: refresh outputs and f.
  void reevaluate();

 private:
  void save_guard();
  void undo_step();
  std::shared_ptr<const Diagram> diagram_;
  Solver solver_;
  double dt_s_;
  std::unique_ptr<Context> c_;
};

}  // namespace pheagle
