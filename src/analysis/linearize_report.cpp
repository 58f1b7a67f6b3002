#include "analysis/linearize_report.h"

#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "sim/units.h"

namespace pheagle {

namespace {
nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json r = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

void to_json(nlohmann::json& j, const LinearModel& m) {
  j = nlohmann::json{{"state_names", m.state_names}, {"input_names", m.input_names},
                     {"output_names", m.output_names}, {"A", matrix_json(m.A)}, {"B", matrix_json(m.B)},
                     {"C", matrix_json(m.C)}, {"D", matrix_json(m.D)}, {"note", m.note}, {"source", m.source}};
}

void to_json(nlohmann::json& j, const TrimResult& t) {
  std::vector<double> state(t.state.data(), t.state.data() + t.state.size());
  std::vector<double> res(t.residual.data(), t.residual.data() + t.residual.size());
  j = nlohmann::json{
      {"vt_fps", std::hypot(t.state[rb::kU], std::hypot(t.state[rb::kV], t.state[rb::kW]))},
      {"alt_ft", -t.state[rb::kDown]},
      {"alpha_rad", t.alpha_rad},
      {"beta_rad", t.beta_rad},
      {"phi_rad", t.phi_rad},
      {"theta_rad", t.theta_rad},
      {"psi_rad", t.psi_rad},
      {"gamma_rad", t.gamma_rad},
      {"turn_rate_radps", t.turn_rate_radps},
      {"elevator_rad", t.inputs.elevator_rad},
      {"aileron_rad", t.inputs.aileron_rad},
      {"rudder_rad", t.inputs.rudder_rad},
      {"throttle", t.inputs.throttle},
      {"density_slugft3", t.inputs.density_slugft3},
      {"load_factor_g", t.load_factor_g},
      {"state_names", {"north_ft", "east_ft", "down_ft", "u_fps", "v_fps", "w_fps", "p_radps", "q_radps",
                       "r_radps", "q0", "q1", "q2", "q3"}},
      {"state", state},
      {"residual_names", {"udot_fps2", "vdot_fps2", "wdot_fps2", "pdot_radps2", "qdot_radps2", "rdot_radps2",
                          "flight_path_fps"}},
      {"residual", res},
      {"max_residual", t.max_residual},
      {"iterations", t.iterations}};
}

}  // namespace pheagle

namespace pheagle::analysis {

void to_json(nlohmann::json& j, const DimensionalDerivatives& d) {
  j = nlohmann::json::object();
  for (const auto& e : derivative_table(d)) j[e.name] = {{"value", e.value}, {"unit", e.unit}};
  j["u0_fps"] = d.u0_fps;
  j["theta0_rad"] = d.theta0_rad;
}

namespace {
std::string matrix_text(const Eigen::MatrixXd& m, const std::vector<std::string>& rows,
                        const std::vector<std::string>& cols) {
  size_t w0 = 4;
  for (const auto& r : rows) w0 = std::max(w0, r.size());
  // Each column as wide as its whole name (a name cut to its last 14
  // characters, "rcraft.east_ft", reads as another name).
  std::vector<size_t> widths;
  for (const auto& c : cols) widths.push_back(std::max<size_t>(14, c.size()));
  std::string s = fmt::format("  {:<{}}", "", w0);
  for (size_t j = 0; j < cols.size(); ++j) s += fmt::format(" {:>{}}", cols[j], widths[j]);
  s += "\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    s += fmt::format("  {:<{}}", rows[size_t(i)], w0);
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += fmt::format(" {:>{}.6g}", m(i, j), widths[size_t(j)]);
    s += "\n";
  }
  return s;
}
}  // namespace

std::string format_linear_model(const LinearModel& m, const std::string& title) {
  std::string s = title + "\n";
  if (!m.note.empty()) s += "  (" + m.note + ")\n";
  s += fmt::format("A ({} x {}): d(row)/dt per column\n", m.A.rows(), m.A.cols());
  s += matrix_text(m.A, m.state_names, m.state_names);
  s += fmt::format("B ({} x {})\n", m.B.rows(), m.B.cols());
  s += matrix_text(m.B, m.state_names, m.input_names);
  const bool identity_c = m.C.rows() == m.C.cols() && m.C.isIdentity(0) && m.D.isZero(0);
  if (identity_c) {
    s += "C = I, D = 0 (outputs: the states)\n";
  } else {
    s += fmt::format("C ({} x {})\n", m.C.rows(), m.C.cols());
    s += matrix_text(m.C, m.output_names, m.state_names);
    s += fmt::format("D ({} x {})\n", m.D.rows(), m.D.cols());
    s += matrix_text(m.D, m.output_names, m.input_names);
  }
  return s;
}

std::string format_trim(const TrimResult& t) {
  const double d = kDegPerRad;
  std::string s;
  s += fmt::format("Trimmed state (residuals after {} iterations, max {:.3g})\n", t.iterations, t.max_residual);
  s += fmt::format("  {:<22} {:>14.6f} ft/s\n", "true airspeed",
                   std::hypot(t.state[rb::kU], std::hypot(t.state[rb::kV], t.state[rb::kW])));
  s += fmt::format("  {:<22} {:>14.6f} ft\n", "altitude", -t.state[rb::kDown]);
  s += fmt::format("  {:<22} {:>14.6f} deg\n", "flight path gamma", t.gamma_rad * d);
  s += fmt::format("  {:<22} {:>14.6f} deg/s\n", "turn rate", t.turn_rate_radps * d);
  s += fmt::format("  {:<22} {:>14.6f} deg\n", "alpha", t.alpha_rad * d);
  s += fmt::format("  {:<22} {:>14.6f} deg\n", "beta", t.beta_rad * d);
  s += fmt::format("  {:<22} {:>14.6f} deg\n", "phi (bank)", t.phi_rad * d);
  s += fmt::format("  {:<22} {:>14.6f} deg\n", "theta (pitch)", t.theta_rad * d);
  s += fmt::format("  {:<22} {:>14.6f} g\n", "load factor", t.load_factor_g);
  const char* names[] = {"u_fps", "v_fps", "w_fps", "p_radps", "q_radps", "r_radps"};
  for (int i = 0; i < 6; ++i)
    s += fmt::format("  {:<22} {:>14.8g}\n", names[i], t.state[rb::kU + i]);
  s += "Controls\n";
  s += fmt::format("  {:<22} {:>14.6f} deg ({:.8g} rad)\n", "elevator", t.inputs.elevator_rad * d, t.inputs.elevator_rad);
  s += fmt::format("  {:<22} {:>14.6f} deg ({:.8g} rad)\n", "aileron", t.inputs.aileron_rad * d, t.inputs.aileron_rad);
  s += fmt::format("  {:<22} {:>14.6f} deg ({:.8g} rad)\n", "rudder", t.inputs.rudder_rad * d, t.inputs.rudder_rad);
  s += fmt::format("  {:<22} {:>14.6f}\n", "throttle (0..1)", t.inputs.throttle);
  s += fmt::format("  {:<22} {:>14.8g} slug/ft^3\n", "density", t.inputs.density_slugft3);
  s += "Residual accelerations\n";
  const char* rn[] = {"udot (ft/s^2)", "vdot (ft/s^2)", "wdot (ft/s^2)", "pdot (rad/s^2)",
                      "qdot (rad/s^2)", "rdot (rad/s^2)", "flight path (ft/s)"};
  for (int i = 0; i < 7; ++i) s += fmt::format("  {:<22} {:>14.3g}\n", rn[i], t.residual[i]);
  return s;
}

std::string format_derivatives(const DimensionalDerivatives& d, double trim_phi_rad) {
  std::string s = fmt::format("Dimensional derivatives (stability axes, U0 = {:.6g} ft/s, theta0 = {:.4g} deg;\n"
                              "  the SAD's analytic small-perturbation derivatives, which assume wings-level "
                              "straight flight)\n",
                              d.u0_fps, d.theta0_rad * kDegPerRad);
  // A banked trim is not the reference condition those derivatives describe:
  // say so where the numbers are, not only in the docs.
  if (std::abs(trim_phi_rad) > 1e-6) {
    s += fmt::format("  NOTE: this trim is banked (phi = {:.3g} deg, a turn); the table below is the "
                     "wings-level reference, not this condition: use the A matrix above for the turn\n",
                     trim_phi_rad * kDegPerRad);
  }
  for (const auto& e : derivative_table(d)) s += fmt::format("  {:<6} {:>14.6g}  {}\n", e.name, e.value, e.unit);
  return s;
}

std::vector<std::string> port_names(const std::vector<std::string>& names) {
  std::map<std::string, int> count;
  auto tail = [](const std::string& n) {
    const auto dot = n.rfind('.');
    return dot == std::string::npos ? n : n.substr(dot + 1);
  };
  for (const auto& n : names) ++count[tail(n)];
  std::vector<std::string> out;
  for (const auto& n : names) {
    std::string t = count[tail(n)] == 1 ? tail(n) : n;
    for (char& ch : t)
      if (ch == '.' || ch == '[' || ch == ']' || ch == ':') ch = '_';
    while (!t.empty() && t.back() == '_') t.pop_back();
    out.push_back(t);
  }
  return out;
}

namespace {
std::string toml_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}
std::string toml_names(const std::vector<std::string>& names) {
  std::string s = "[";
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + toml_string(names[i]);
  return s + "]";
}
std::string toml_matrix(const Eigen::MatrixXd& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    s += i ? ",\n     [" : "[";
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += fmt::format("{}{:.17g}", j ? ", " : "", m(i, j) == 0 ? 0.0 : m(i, j));
    s += "]";
  }
  return s + "]";
}
}  // namespace

std::string state_space_toml(const LinearModel& m, const std::string& header) {
  std::string s;
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) s += "# " + line + "\n";
  s += "type = \"state_space\"\n";
  s += "source = " + toml_string(m.source) + "\n";
  s += "note = " + toml_string(m.note) + "\n";
  s += "state_names = " + toml_names(port_names(m.state_names)) + "\n";
  s += "input_names = " + toml_names(port_names(m.input_names)) + "\n";
  s += "output_names = " + toml_names(port_names(m.output_names)) + "\n";
  s += "A = " + toml_matrix(m.A) + "\n";
  s += "B = " + toml_matrix(m.B) + "\n";
  s += "C = " + toml_matrix(m.C) + "\n";
  s += "D = " + toml_matrix(m.D) + "\n";
  return s;
}

}  // namespace pheagle::analysis
