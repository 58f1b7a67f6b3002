#pragma once
// Numerical linearization of any built diagram about the state of one of its
// contexts:
//   x' = f(x, u),  y = g(x, u)   ->   A = df/dx, B = df/du, C = dg/dx, D = dg/du
// by central differences through Diagram::evaluate (the blocks' own code, so
// every block, wire and unit of the scenario is in the model).
//
// The work is done on a scratch context made from the diagram and copied from
// the given one (Diagram::make_context + Context::copy_run_from): the given
// context (a live flight's, say) is never touched, and several
// linearizations may run at once on one diagram.
//
// States: every continuous state of the diagram (Context::x, named
//   "block.state"), except that a declared unit quaternion
//   (Block::declare_quaternion_state, Diagram::quaternion_offsets: the
//   6-DOF's, the kinematics block's) is given Euler angles instead: q0..q3 are
//   replaced by block.phi_rad, block.theta_rad, block.psi_rad (with the
//   quaternion's prefix, if any), the quaternion is formed from them, and
//   their rates are the Euler rates of the quaternion rate (d euler/dq . qdot,
//   by a central difference along qdot). So a 6-DOF gives the textbook 12
//   states. Discrete states are held.
// Inputs: chosen source blocks, perturbed through the parameter each declares
//   to add exactly to its output (Block::perturbation_param: the `offset` of
//   a shape source, the `value` of a constant). The signal then moves by
//   exactly the perturbation, at any time, and nothing in the diagram is
//   rewired (the mechanism works for any source the scenario built, default
//   controls included). A block that declares none is refused.
// Outputs: chosen signals "block.port" (or "block.port[i]", or an input
//   "block.input": what it reads).
// Steps: 1e-6 of each variable's size, at least 1e-6 in its unit.
#include <string>
#include <vector>

#include "fdm/state_space.h"
#include "sim/context.h"
#include "sim/diagram.h"

namespace pheagle::analysis {

struct DiagramInput {
  std::string block;  // a source block, e.g. "elevator"
  std::string name;   // the model's name for it, e.g. "elevator_rad" ("" = block name)
};

struct DiagramLinearization {
  LinearModel model;
  // Index in model states of each Context::x element, or -1 for a
  // quaternion component (then replaced by Euler angles).
  std::vector<int> state_of_x;
};

// Linearizes at time t_s about the states and parameters of `at` (a context
// of `diagram`), which is left untouched. InputError for an unknown block or
// signal, or an input block that declares no perturbation parameter.
DiagramLinearization linearize_diagram(const Diagram& diagram, const Context& at,
                                       const std::vector<DiagramInput>& inputs,
                                       const std::vector<std::string>& outputs, double t_s = 0.0);

}  // namespace pheagle::analysis
