#include "analysis/linearize_diagram.h"

#include <algorithm>
#include <cmath>

#include "fdm/rigid_body.h"

namespace pheagle::analysis {

namespace {

// A quaternion block: where its q0 sits in x, where its Euler angles sit in z.
struct QuatSlot {
  int x_q0;
  int z_phi;
};

struct Coordinates {
  std::vector<int> state_of_x;  // x index -> z index (-1: quaternion component)
  std::vector<int> x_of_z;      // z index -> x index (-1: an Euler angle)
  std::vector<QuatSlot> quats;
  std::vector<std::string> names;
};

// "block." + the quaternion's prefix, for the declared quaternion whose q0 is
// at x offset `x_q0` (its q0 state is named prefix + "q0").
std::string euler_prefix(const Diagram& d, int x_q0) {
  for (const auto& b : d.blocks()) {
    const int xo = d.continuous_offset(*b);
    for (const auto& q : b->quaternions()) {
      if (xo + q.first_state != x_q0) continue;
      std::string s = b->continuous_states()[size_t(q.first_state)].name;
      if (s.size() >= 2 && s.compare(s.size() - 2, 2, "q0") == 0) s.resize(s.size() - 2);
      return b->name() + "." + s;
    }
  }
  PHEAGLE_ASSERT(false && "a quaternion offset no block declares");
}

Coordinates coordinates_of(const Diagram& d) {
  Coordinates c;
  const auto& names = d.continuous_state_names();
  const auto& q0s = d.quaternion_offsets();
  const int n = d.num_continuous_states();
  c.state_of_x.assign(size_t(n), -1);
  for (int i = 0; i < n; ++i) {
    if (std::find(q0s.begin(), q0s.end(), i) != q0s.end()) {
      const std::string prefix = euler_prefix(d, i);
      c.quats.push_back({i, static_cast<int>(c.names.size())});
      for (const char* e : {"phi_rad", "theta_rad", "psi_rad"}) {
        c.names.push_back(prefix + e);
        c.x_of_z.push_back(-1);
      }
      i += 3;
      continue;
    }
    c.state_of_x[size_t(i)] = static_cast<int>(c.names.size());
    c.names.push_back(names[size_t(i)]);
    c.x_of_z.push_back(i);
  }
  return c;
}

struct Evaluator {
  const Diagram& d;
  Context& scratch;  // never the caller's context
  const Coordinates& c;
  std::vector<size_t> param_at;  // per input: its perturbation parameter in Context::params
  std::vector<size_t> out_at;    // per output: its number in Context::signals
  std::vector<double> u0;
  double t;
  std::vector<double> x, xdot;

  void set_inputs(const Eigen::VectorXd& u) {
    if (param_at.empty()) return;
    for (size_t k = 0; k < param_at.size(); ++k) scratch.params[param_at[k]] = u[Eigen::Index(k)];
    // As after a live change: a block refreshes what it derives from them.
    d.refresh_derived(scratch);
  }
  // (zdot, y) at (z, u).
  void eval(const Eigen::VectorXd& z, const Eigen::VectorXd& u, Eigen::VectorXd& zdot, Eigen::VectorXd& y) {
    for (size_t i = 0; i < c.x_of_z.size(); ++i)
      if (c.x_of_z[i] >= 0) x[size_t(c.x_of_z[i])] = z[Eigen::Index(i)];
    for (const auto& q : c.quats) {
      const Quaternion4 qq = quaternion_from_euler(
          EulerAngles{z[q.z_phi], z[q.z_phi + 1], z[q.z_phi + 2]});
      for (int k = 0; k < 4; ++k) x[size_t(q.x_q0 + k)] = qq[k];
    }
    set_inputs(u);
    d.evaluate(scratch, t, x.data(), xdot.data(), true);
    zdot.resize(Eigen::Index(c.names.size()));
    for (size_t i = 0; i < c.x_of_z.size(); ++i)
      if (c.x_of_z[i] >= 0) zdot[Eigen::Index(i)] = xdot[size_t(c.x_of_z[i])];
    for (const auto& q : c.quats) {
      const Quaternion4 q0(x[size_t(q.x_q0)], x[size_t(q.x_q0 + 1)], x[size_t(q.x_q0 + 2)], x[size_t(q.x_q0 + 3)]);
      const Quaternion4 qd(xdot[size_t(q.x_q0)], xdot[size_t(q.x_q0 + 1)], xdot[size_t(q.x_q0 + 2)],
                           xdot[size_t(q.x_q0 + 3)]);
      // d euler/dt = (d euler/dq) qdot, as a central difference along qdot.
      const double eps = 1e-6 / std::max(1e-12, qd.norm());
      const EulerAngles ep = euler_from_quaternion((q0 + eps * qd).normalized());
      const EulerAngles em = euler_from_quaternion((q0 - eps * qd).normalized());
      auto wrap = [](double a) { return std::remainder(a, 2 * 3.141592653589793); };
      const double k = 1.0 / (2 * eps);
      zdot[q.z_phi] = qd.norm() > 0 ? wrap(ep.phi_rad - em.phi_rad) * k : 0.0;
      zdot[q.z_phi + 1] = qd.norm() > 0 ? wrap(ep.theta_rad - em.theta_rad) * k : 0.0;
      zdot[q.z_phi + 2] = qd.norm() > 0 ? wrap(ep.psi_rad - em.psi_rad) * k : 0.0;
    }
    y.resize(Eigen::Index(out_at.size()));
    for (size_t i = 0; i < out_at.size(); ++i) y[Eigen::Index(i)] = scratch.signals[out_at[i]];
  }
};

}  // namespace

DiagramLinearization linearize_diagram(const Diagram& d, const Context& at, const std::vector<DiagramInput>& inputs,
                                       const std::vector<std::string>& outputs, double t_s) {
  const Coordinates c = coordinates_of(d);
  // The scratch context: the run of `at` (states, live parameters, caches),
  // without its host bindings; everything below perturbs only this one.
  const std::unique_ptr<Context> scratch = d.make_context(at.seed);
  scratch->copy_run_from(at);
  Evaluator ev{d, *scratch, c, {}, {}, {}, t_s, {}, {}};
  for (const auto& in : inputs) {
    const Block* b = d.find_block(in.block);
    if (!b) throw InputError(SourcePlace{}, "linearization input", "a source block of the diagram", "'" + in.block + "'");
    const int p = b->perturbation_param();
    if (p < 0)
      throw InputError(SourcePlace{}, "linearization input '" + in.block + "'",
                       "a shape source (with an `offset`) or a constant (with a `value`): a source whose "
                       "parameter adds to its output",
                       "a '" + b->type() + "' block");
    const ParamInfo& info = b->params()[size_t(p)];
    if (info.size() != 1)
      throw InputError(SourcePlace{}, "linearization input '" + in.block + "'", "a scalar source",
                       std::to_string(info.size()) + " values");
    const std::span<const double> value = d.param(*scratch, in.block, info.name);
    ev.param_at.push_back(size_t(value.data() - scratch->params.data()));
    ev.u0.push_back(value[0]);
  }
  for (const auto& o : outputs) {
    const SignalSlot s = d.find_signal_or_input(o);
    if (s.size != 1)
      throw InputError(SourcePlace{}, "linearization output", "a scalar signal (write block.port[i])",
                       "'" + o + "' of size " + std::to_string(s.size));
    ev.out_at.push_back(size_t(s.offset));
  }
  const std::vector<double>& x0 = at.x;
  ev.x = x0;
  ev.xdot.assign(x0.size(), 0.0);

  const auto nz = Eigen::Index(c.names.size()), m = Eigen::Index(inputs.size()), p = Eigen::Index(outputs.size());
  Eigen::VectorXd z0(nz), u0(m);
  for (Eigen::Index i = 0; i < nz; ++i)
    if (c.x_of_z[size_t(i)] >= 0) z0[i] = x0[size_t(c.x_of_z[size_t(i)])];
  for (const auto& q : c.quats) {
    const Quaternion4 qq(x0[size_t(q.x_q0)], x0[size_t(q.x_q0 + 1)], x0[size_t(q.x_q0 + 2)], x0[size_t(q.x_q0 + 3)]);
    const EulerAngles e = euler_from_quaternion(qq.normalized());
    z0[q.z_phi] = e.phi_rad;
    z0[q.z_phi + 1] = e.theta_rad;
    z0[q.z_phi + 2] = e.psi_rad;
  }
  for (Eigen::Index k = 0; k < m; ++k) u0[k] = ev.u0[size_t(k)];

  DiagramLinearization out;
  LinearModel& lm = out.model;
  lm.A.resize(nz, nz);
  lm.B.resize(nz, m);
  lm.C.resize(p, nz);
  lm.D.resize(p, m);
  Eigen::VectorXd fp, fm, yp, ym;
  for (Eigen::Index j = 0; j < nz; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(z0[j]));
    Eigen::VectorXd zp = z0, zm = z0;
    zp[j] += h;
    zm[j] -= h;
    ev.eval(zp, u0, fp, yp);
    ev.eval(zm, u0, fm, ym);
    lm.A.col(j) = (fp - fm) / (2 * h);
    lm.C.col(j) = (yp - ym) / (2 * h);
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(u0[j]));
    Eigen::VectorXd up = u0, um = u0;
    up[j] += h;
    um[j] -= h;
    ev.eval(z0, up, fp, yp);
    ev.eval(z0, um, fm, ym);
    lm.B.col(j) = (fp - fm) / (2 * h);
    lm.D.col(j) = (yp - ym) / (2 * h);
  }

  lm.state_names = c.names;
  for (const auto& in : inputs) lm.input_names.push_back(in.name.empty() ? in.block : in.name);
  lm.output_names = outputs;
  lm.note = "diagram linearized numerically (central differences) about its state at t = " + std::to_string(t_s) + " s";
  lm.source = "pheagle analysis/linearize_diagram";
  out.state_of_x = c.state_of_x;
  return out;
}

}  // namespace pheagle::analysis
