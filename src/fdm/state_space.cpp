#include "fdm/state_space.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "sim/input_error.h"

namespace pheagle {

namespace {

std::string size_text(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

bool valid_identifier(const std::string& s) {
  if (s.empty()) return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

// A list of `count` distinct port/state names, or empty when the key is absent.
std::vector<std::string> read_names(const Config& params, std::string_view key, int count,
                                    const std::string& what) {
  if (!params.has(key)) return {};
  std::vector<std::string> names = params.strings(key);
  if (static_cast<int>(names.size()) != count)
    params.fail(key, std::to_string(count) + " names (one per " + what + ")",
                std::to_string(names.size()) + " names");
  std::set<std::string, std::less<>> seen;
  for (const auto& n : names) {
    if (!valid_identifier(n))
      params.fail(key, "names of letters, digits and '_' (such as \"q_radps\")", "\"" + n + "\"");
    if (!seen.insert(n).second) params.fail(key, "distinct names", "\"" + n + "\" twice");
  }
  return names;
}

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool all_finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

}  // namespace

std::string unit_from_name(const std::string& name) {
  // Longest suffixes first: "_radps" must not be read as "_s".
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_radps", "rad/s"}, {"_degps", "deg/s"}, {"_fps", "ft/s"}, {"_rad", "rad"},
      {"_deg", "deg"},     {"_ft", "ft"},       {"_kt", "kt"},    {"_lbf", "lbf"},
      {"_psf", "psf"},     {"_g", "g"},         {"_s", "s"},
  };
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return unit;
  }
  return "";
}

std::string state_name(int i) {
  // Appended, not "x" + to_string: GCC 12 warns falsely (-Wrestrict) on that.
  std::string s = std::to_string(i + 1);
  s.insert(s.begin(), 'x');
  return s;
}

void read_linear_names(const Config& params, LinearModel& model) {
  const int n = model.num_states(), m = model.num_inputs(), p = model.num_outputs();
  model.state_names = read_names(params, "state_names", n, "state, the rows of A");
  model.input_names = read_names(params, "input_names", m, "input, the columns of B");
  model.output_names = read_names(params, "output_names", p, "output, the rows of C");
  if (model.state_names.empty())
    for (int i = 0; i < n; ++i) model.state_names.push_back(state_name(i));
  model.note = params.string("note", "");
  model.source = params.string("source", "");
}

LinearModel read_linear_model(const Config& params) {
  LinearModel model;
  model.A = params.matrix("A");
  const auto n = model.A.rows();
  if (n < 1 || model.A.cols() != n)
    params.fail("A", "a square matrix with at least one row (n x n)", size_text(model.A));

  model.B = params.matrix("B");
  if (model.B.rows() != n || model.B.cols() < 1)
    params.fail("B", std::to_string(n) + " rows (one per state of A) and at least one column; "
                     "write a column as [[b1], [b2], ...]",
                size_text(model.B));
  const auto m = model.B.cols();

  if (params.has("C")) {
    model.C = params.matrix("C");
    if (model.C.cols() != n || model.C.rows() < 1)
      params.fail("C", "at least one row of " + std::to_string(n) + " columns (one per state)",
                  size_text(model.C));
  } else {
    model.C = Eigen::MatrixXd::Identity(n, n);
  }
  const auto p = model.C.rows();

  if (params.has("D")) {
    model.D = params.matrix("D");
    if (model.D.rows() != p || model.D.cols() != m)
      params.fail("D", std::to_string(p) + " x " + std::to_string(m) +
                           " (rows of C x columns of B)",
                  size_text(model.D));
  } else {
    model.D = Eigen::MatrixXd::Zero(p, m);
  }
  // Config::matrix already rejects non-finite entries; kept as a bug check.
  PHEAGLE_ASSERT(all_finite(model.A) && all_finite(model.B) && all_finite(model.C) &&
                 all_finite(model.D));
  read_linear_names(params, model);
  return model;
}

Eigen::VectorXd read_initial_state(const Config& params, int n) {
  if (!params.has("x0")) return Eigen::VectorXd::Zero(n);
  const std::vector<double> v = params.numbers("x0");
  if (static_cast<int>(v.size()) != n)
    params.fail("x0", std::to_string(n) + " numbers (one per state)",
                std::to_string(v.size()) + " numbers");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

StateSpace::StateSpace(std::string type, std::string name, LinearModel model, Time time,
                       Eigen::VectorXd x0, int update_every)
    : Block(std::move(type), std::move(name)), model_(std::move(model)), time_(time),
      x0_(std::move(x0)) {
  const int n = model_.num_states(), m = model_.num_inputs(), p = model_.num_outputs();
  PHEAGLE_ASSERT(n >= 1 && m >= 1 && p >= 1);
  PHEAGLE_ASSERT(model_.A.cols() == n && model_.B.rows() == n && model_.C.cols() == n);
  PHEAGLE_ASSERT(model_.D.rows() == p && model_.D.cols() == m);
  PHEAGLE_ASSERT(static_cast<int>(model_.state_names.size()) == n);
  PHEAGLE_ASSERT(model_.input_names.empty() || static_cast<int>(model_.input_names.size()) == m);
  PHEAGLE_ASSERT(model_.output_names.empty() ||
                 static_cast<int>(model_.output_names.size()) == p);
  PHEAGLE_ASSERT(x0_.size() == n);
  PHEAGLE_ASSERT(update_every >= 1 && (update_every == 1 || time_ == Time::discrete));

  // Feedthrough per input column and per output row, decided from D once.
  std::vector<char> col_nonzero(static_cast<size_t>(m)), row_nonzero(static_cast<size_t>(p));
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < m; ++j)
      if (model_.D(i, j) != 0.0) {
        row_nonzero[static_cast<size_t>(i)] = 1;
        col_nonzero[static_cast<size_t>(j)] = 1;
      }
  const bool any_d = !model_.D.isZero(0.0);

  if (model_.input_names.empty()) {
    const InputPort u = declare_input("u", m, "", any_d, "model input vector (perturbation from trim)", true);
    for (int j = 0; j < m; ++j) {
      in_port_.push_back(u);
      in_elem_.push_back(j);
    }
  } else {
    for (int j = 0; j < m; ++j) {
      const std::string& nm = model_.input_names[static_cast<size_t>(j)];
      in_port_.push_back(declare_input(nm, 1, unit_from_name(nm), col_nonzero[static_cast<size_t>(j)] != 0,
                                       "model input " + std::to_string(j + 1) +
                                           " (column of B); unconnected reads 0 (trim)",
                                       true));
      in_elem_.push_back(0);
    }
  }
  if (model_.output_names.empty()) {
    const OutputPort y = declare_output("y", p, "", any_d, "model output vector y = C x + D u");
    for (int i = 0; i < p; ++i) {
      out_port_.push_back(y);
      out_elem_.push_back(i);
      row_direct_.push_back(any_d ? 1 : 0);
    }
  } else {
    for (int i = 0; i < p; ++i) {
      const std::string& nm = model_.output_names[static_cast<size_t>(i)];
      const bool direct = row_nonzero[static_cast<size_t>(i)] != 0;
      const OutputPort y = declare_output(nm, 1, unit_from_name(nm), direct,
                                          "model output " + std::to_string(i + 1) + " (row of C)");
      out_port_.push_back(y);
      out_elem_.push_back(0);
      row_direct_.push_back(direct ? 1 : 0);
      if (!direct || model_.input_names.empty()) continue;
      // This output reads only the inputs of its row's nonzero D entries.
      std::vector<InputPort> from;
      for (int j = 0; j < m; ++j)
        if (model_.D(i, j) != 0.0) from.push_back(in_port_[static_cast<size_t>(j)]);
      set_feedthrough(y, std::move(from));
    }
  }
  for (const auto& s : model_.state_names) {
    if (time_ == Time::continuous)
      declare_continuous_state(s, unit_from_name(s));
    else
      declare_discrete_state(s, unit_from_name(s));
  }
  const char* store = " (column-major)";
  auto values = [](const auto& mat) { return std::vector<double>(mat.data(), mat.data() + mat.size()); };
  declare_param("A", values(model_.A), "", false, std::string("state matrix, n x n") + store);
  declare_param("B", values(model_.B), "", false, std::string("input matrix, n x m") + store);
  declare_param("C", values(model_.C), "", false, std::string("output matrix, p x n") + store);
  declare_param("D", values(model_.D), "", false, std::string("feedthrough matrix, p x m") + store);
  declare_param("x0", values(x0_), "", false, "initial state");
  if (update_every > 1) set_update_every(update_every);
}

void StateSpace::initialize(const BlockContext&, double* x, double* xd) const {
  double* dst = time_ == Time::continuous ? x : xd;
  for (int i = 0; i < model_.num_states(); ++i) dst[i] = x0_(i);
}

double StateSpace::input(const BlockContext& c, int j) const {
  return c.in(in_port_[static_cast<size_t>(j)])[in_elem_[static_cast<size_t>(j)]];
}

double StateSpace::output_row(const BlockContext& c, int i, const double* x, bool with_d) const {
  double y = 0;
  for (int k = 0; k < model_.num_states(); ++k) y += model_.C(i, k) * x[k];
  if (with_d)
    for (int j = 0; j < model_.num_inputs(); ++j)
      if (model_.D(i, j) != 0.0) y += model_.D(i, j) * input(c, j);  // only feedthrough inputs
  return y;
}

void StateSpace::write_outputs(const BlockContext& c, const double* x, bool direct_phase) const {
  for (int i = 0; i < model_.num_outputs(); ++i) {
    const bool direct = row_direct_[static_cast<size_t>(i)] != 0;
    if (direct != direct_phase) continue;
    c.out(out_port_[static_cast<size_t>(i)])[out_elem_[static_cast<size_t>(i)]] =
        output_row(c, i, x, direct);
  }
}

void StateSpace::calc_state_outputs(const BlockContext& c) const {
  write_outputs(c, time_ == Time::continuous ? c.x() : c.xd(), false);
}

void StateSpace::calc_direct_outputs(const BlockContext& c) const {
  write_outputs(c, time_ == Time::continuous ? c.x() : c.xd(), true);
}

void StateSpace::linear_step(const BlockContext& c, const double* x, double* dst) const {
  const int n = model_.num_states(), m = model_.num_inputs();
  for (int i = 0; i < n; ++i) {
    double v = 0;
    for (int k = 0; k < n; ++k) v += model_.A(i, k) * x[k];
    for (int j = 0; j < m; ++j) v += model_.B(i, j) * input(c, j);
    dst[i] = v;
  }
}

void StateSpace::calc_derivatives(const BlockContext& c, double* xdot) const {
  if (time_ == Time::continuous) linear_step(c, c.x(), xdot);
}

void StateSpace::calc_update(const BlockContext& c, double* xd_next) const {
  if (time_ == Time::discrete) linear_step(c, c.xd(), xd_next);
}

namespace {

std::unique_ptr<Block> make_continuous(const std::string& name, const Config& params,
                                       const LoadContext&) {
  LinearModel model = read_linear_model(params);
  Eigen::VectorXd x0 = read_initial_state(params, model.num_states());
  return std::make_unique<StateSpace>("state_space", name, std::move(model),
                                      StateSpace::Time::continuous, std::move(x0));
}

std::unique_ptr<Block> make_discrete(const std::string& name, const Config& params,
                                     const LoadContext& load) {
  LinearModel model = read_linear_model(params);
  Eigen::VectorXd x0 = read_initial_state(params, model.num_states());
  int every = 1;
  if (params.has("sample_s")) {
    const double t = params.number("sample_s", "s");
    const double k = std::round(t / load.dt_s);
    if (!(t > 0) || k < 1 || std::abs(k * load.dt_s - t) > 1e-9 * std::max(t, 1.0))
      params.fail("sample_s",
                  "a positive multiple of the base step (dt = " + number_text(load.dt_s) + " s)",
                  params.describe("sample_s"));
    every = static_cast<int>(k);
  }
  return std::make_unique<StateSpace>("discrete_state_space", name, std::move(model),
                                      StateSpace::Time::discrete, std::move(x0), every);
}

}  // namespace

BlockType state_space_block_type() {
  return BlockType{
      "state_space", "linear",
      "continuous linear state space x' = Ax + Bu, y = Cx + Du, with named states and ports",
      "x' = A x + B u\n"
      "y  = C x + D u          (C defaults to I, D to 0)\n"
      "Named inputs/outputs give one size-1 port each; otherwise ports u and y.\n"
      "An output is direct only where its row of D is nonzero.",
      "# a damped oscillator, wn = 2 rad/s, zeta = 0.1, unit static gain\n"
      "A = [[0, 1], [-4, -0.4]]\n"
      "B = [[0], [4]]\n"
      "C = [[1, 0]]\n"
      "state_names = [\"pos_ft\", \"vel_fps\"]\n"
      "input_names = [\"cmd_ft\"]\n"
      "output_names = [\"pos_ft\"]\n"
      "x0 = [0, 0]\n",
      make_continuous};
}

BlockType discrete_state_space_block_type() {
  return BlockType{
      "discrete_state_space", "linear",
      "discrete linear state space x[k+1] = Ax[k] + Bu[k], y = Cx + Du, held between samples",
      "x[k+1] = A x[k] + B u[k]   (at each sample: every N base steps, or sample_s)\n"
      "y[k]   = C x[k] + D u[k]   (zero-order hold between samples)",
      "# first-order low-pass, pole 0.9 per sample, unit static gain\n"
      "A = [[0.9]]\n"
      "B = [[0.1]]\n"
      "sample_s = 0.02\n",
      make_discrete};
}

}  // namespace pheagle
