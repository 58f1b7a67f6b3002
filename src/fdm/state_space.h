#pragma once
// Linear time-invariant systems: the one engine behind "state_space",
// "discrete_state_space" and "transfer_function" (a transfer function is
// only another way to write the matrices, see fdm/transfer_function.h).
//
// @system StateSpace
//   Continuous:  x' = A x + B u        Discrete: x[k+1] = A x[k] + B u[k]
//                y  = C x + D u                  y[k]   = C x[k] + D u[k]
//   A n x n, B n x m, C p x n, D p x m (D defaults to zeros, C to identity).
//   Inputs:  one port of size 1 per name in `input_names` (unit from the name's
//            suffix: elevator_rad -> rad), or one vector port `u` (size m,
//            unit "") when no names are given. Unconnected inputs read 0,
//            which for a perturbation model means "at trim".
//   Outputs: one port of size 1 per name in `output_names`, or one vector port
//            `y` (size p). An output is direct (computed after its inputs)
//            only when its row of D is nonzero, and an input is feedthrough
//            only when its column of D is nonzero: a loop closed around a
//            D = 0 model (every airframe model) is not an algebraic loop.
//            With named ports, a direct output reads only the inputs where
//            its row of D is nonzero (per-pair feedthrough).
//   States:  n continuous states (or n discrete states for the discrete
//            form), named by `state_names` (x1..xn by default); x0 initial.
//   Params:  A, B, C, D, x0 (column-major storage; not tunable: the ports
//            and feedthrough were decided from them at load).
//   Linear aircraft models output perturbations about trim: the scenario sums
//   trim speed and attitude back in before the kinematics block (the thesis's
//   "Modifications required to fly").
//
// Scenario keys: A, B, C, D, x0, state_names, input_names, output_names,
// sample_s (discrete only: a multiple of the base step; the loader's `every`,
// applied after the factory, overrides it), note, source (free text
// on where a model's numbers come from; kept in the model, not used).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"
#include "sim/config.h"

namespace pheagle {

// Immutable model data. Names may be empty (then vector ports u / y).
struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> state_names;   // size n (always filled by validate)
  std::vector<std::string> input_names;   // size m, or empty
  std::vector<std::string> output_names;  // size p, or empty
  std::string note, source;

  int num_states() const { return static_cast<int>(A.rows()); }
  int num_inputs() const { return static_cast<int>(B.cols()); }
  int num_outputs() const { return static_cast<int>(C.rows()); }
};

// The unit a signal name carries by the project's suffix convention
// (alt_ft -> ft, vt_fps -> ft/s, q_radps -> rad/s, nz_g -> g, elevator_rad ->
// rad, tau_s -> s, ...); "" when the suffix is not a known unit.
std::string unit_from_name(const std::string& name);

// "x1", "x2", ...: the name of state i (0-based) when none is given.
std::string state_name(int i);

// Reads A, B, C, D and the name lists from a block's table, checking sizes,
// finiteness and names; errors name the key and the sizes found.
LinearModel read_linear_model(const Config& params);
// Reads only input_names / output_names / note / source into `model` and then
// validates it (for models whose matrices come from elsewhere, such as a
// transfer function).
void read_linear_names(const Config& params, LinearModel& model);
// Initial state `x0` (zeros when absent), length n.
Eigen::VectorXd read_initial_state(const Config& params, int n);

class StateSpace final : public Block {
 public:
  enum class Time { continuous, discrete };
  // `model` must be valid (read_linear_model checks it; code that builds one
  // by hand is asserted). update_every > 1 only for Time::discrete.
  StateSpace(std::string type, std::string name, LinearModel model, Time time,
             Eigen::VectorXd x0, int update_every = 1);

  const LinearModel& model() const { return model_; }
  Time time() const { return time_; }

  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;

 private:
  // Input element j of the model (0..m-1), from its port.
  double input(const BlockContext& c, int j) const;
  // y_i = C_i x (+ D_i u when with_d).
  double output_row(const BlockContext& c, int i, const double* x, bool with_d) const;
  void write_outputs(const BlockContext& c, const double* x, bool direct_phase) const;
  // A x + B u into dst (derivative or next discrete state).
  void linear_step(const BlockContext& c, const double* x, double* dst) const;

  // Fixed at load (declared as non-tunable parameters for documentation).
  LinearModel model_;
  Time time_;
  Eigen::VectorXd x0_;
  // Port of each model input/output element, and the element's offset inside it.
  std::vector<InputPort> in_port_;
  std::vector<OutputPort> out_port_;
  std::vector<int> in_elem_, out_elem_;
  std::vector<char> row_direct_;  // row i of D is nonzero
};

// Registry entries (fdm/linear_blocks.cpp adds them).
BlockType state_space_block_type();
BlockType discrete_state_space_block_type();

}  // namespace pheagle
