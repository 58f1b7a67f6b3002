// The analysis commands of issue 4:
//   pheagle trim SCENARIO       trim the scenario's aircraft (fdm/trim.h)
//   pheagle linearize SCENARIO  A, B, C, D about trim: numerical (6-DOF and any
//                               diagram) and analytic (Archangel); text, TOML, JSON
//   pheagle modes SCENARIO      named modes and MIL-F-8785C levels
//   pheagle sweep SCENARIO      chirp a control, record, export, identify, Bode plot
//   pheagle identify CSV        the same identification from a recorded flight
//   pheagle rootlocus SCENARIO  closed-loop poles of one loop u = -k y as k varies
// and the standard figures of `pheagle run --plot` (write_run_plots).
// Trim settings (--speed, --alt, --gamma, --bank, --turn-rate) become [trim]
// keys of the scenario (as with --set trim.KEY=VALUE), so the command trims
// exactly what `pheagle run` would fly from that [trim].
#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <cstring>
#include <map>
#include <sstream>
#include <spdlog/spdlog.h>

#include "analysis/analysis_json.h"
#include "analysis/archangel.h"
#include "analysis/channel_export.h"
#include "analysis/fit_quality.h"
#include "analysis/handling_qualities.h"
#include "analysis/identification.h"
#include "analysis/linearize_diagram.h"
#include "analysis/linearize_report.h"
#include "analysis/linearize_sixdof.h"
#include "analysis/modes.h"
#include "analysis/plot.h"
#include "analysis/root_locus.h"
#include "analysis/run_figures.h"
#include "analysis/sweep.h"
#include "cli/data_file_option.h"
#include "cli/subcommands.h"
#include "fdm/sixdof_block.h"
#include "app/sad_scenario.h"
#include "app/scenario.h"
#include "sim/simulation.h"
#include "sim/option_quantity.h"
#include "sim/units.h"
#include "sources/csv_series.h"

namespace pheagle::cli {

namespace fs = std::filesystem;
using namespace pheagle::analysis;

namespace {

// ---- shared: scenario loading with trim settings ---------------------------

struct TrimArgs {
  std::string speed, alt, gamma, bank, turn_rate;
};

struct ScenarioArgs {
  std::string scenario;
  std::vector<std::string> sets;
  TrimArgs trim;
};

void add_scenario_options(CLI::App* cmd, ScenarioArgs& a, bool trim_options) {
  cmd->add_option("scenario", a.scenario, "Scenario file (TOML; a shipped one by name), or a bare SAD file (the 6-DOF at its trim point)")->required()->transform(data_file("scenarios", "scenario file"));
  cmd->add_option("--set", a.sets, "Override a scenario key, e.g. --set sim.dt_s=0.005");
  if (!trim_options) return;
  cmd->add_option("--speed", a.trim.speed, "Trim true airspeed, ft/s or with a unit (\"90 kt\"); default the scenario's [trim] or the SAD's U1");
  cmd->add_option("--alt", a.trim.alt, "Trim altitude, ft or with a unit (\"300 m\"); default the SAD's");
  cmd->add_option("--gamma", a.trim.gamma, "Flight path angle, rad or with a unit (\"3 deg\"), + climbing");
  cmd->add_option("--bank", a.trim.bank, "Bank angle of a steady coordinated turn (\"30 deg\")");
  cmd->add_option("--turn-rate", a.trim.turn_rate, "Turn rate of a steady coordinated turn (\"3 deg/s\"), instead of --bank");
}

// The scenario file's text as a Config; a bare SAD file reads as the
// scenario that flies it at its own trim point (app/sad_scenario.h).
Config scenario_config(const ScenarioArgs& a) {
  if (is_sad_file(a.scenario)) return Config::parse(sad_scenario_text(a.scenario), a.scenario);
  return Config::load_file(a.scenario);
}

// Loads the scenario; with trim = true it always has [trim] (the command's
// settings replace the file's, key by key).
Scenario load(const ScenarioArgs& a, bool trim) {
  std::vector<ScenarioOverride> o;
  for (const auto& s : a.sets) o.push_back(parse_override(s));
  if (!a.trim.bank.empty() && !a.trim.turn_rate.empty())
    throw InputError(SourcePlace{"--bank", 0, 0}, "steady turn", "either --bank or --turn-rate",
                     "both (--bank " + a.trim.bank + ", --turn-rate " + a.trim.turn_rate + ")");
  if (trim) {
    const Config file = scenario_config(a);
    const Config t = file.table("trim");
    auto set = [&](const char* key, const std::string& v, std::initializer_list<const char*> clears) {
      if (v.empty()) return;
      for (const char* c : clears)
        if (t.has(c)) throw InputError(SourcePlace{"--" + std::string(key), 0, 0}, "trim setting",
                                       std::string("a scenario without [trim] ") + c + " (it conflicts with --" + key + ")",
                                       t.place(c).str() + ": " + c + " = " + t.describe(c));
      o.push_back({std::string("trim.") + key, v});
    };
    if (t.has("vt_fps")) {  // --speed replaces the file's vt_fps (units accepted either way)
      if (!a.trim.speed.empty()) o.push_back({"trim.vt_fps", a.trim.speed});
    } else {
      set("speed", a.trim.speed, {});
    }
    set("alt_ft", a.trim.alt, {});
    set("gamma", a.trim.gamma, {});
    set("bank", a.trim.bank, {"turn_rate"});
    set("turn_rate", a.trim.turn_rate, {"bank"});
    // An empty [trim] (all defaults) when neither the file nor the command has one.
    if (!file.has("trim") && a.trim.speed.empty() && a.trim.alt.empty() && a.trim.gamma.empty() &&
        a.trim.bank.empty() && a.trim.turn_rate.empty())
      o.push_back({"trim.gamma", "0"});
  }
  if (is_sad_file(a.scenario))
    return load_scenario_text(sad_scenario_text(a.scenario), a.scenario, fs::path(a.scenario).parent_path(), o);
  return load_scenario(a.scenario, o);
}

const SixDofModel& aircraft_model(const Scenario& sc, const std::string& file) {
  const Block* b = sc.diagram->find_block("aircraft");
  const auto* a = dynamic_cast<const SixDofBlock*>(b);
  if (!a)
    throw InputError(SourcePlace{file, 0, 0}, "scenario", "an [aircraft] (the SAD 6-DOF) to trim and linearize",
                     "a diagram without one");
  return a->model();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  if (!f) throw InputError(SourcePlace{p.string(), 0, 0}, "output file", "a writable path", "cannot open");
  f << text;
}

void write_json(const std::string& file, const nlohmann::json& j) {
  if (file.empty()) return;
  if (fs::path(file).has_parent_path()) fs::create_directories(fs::path(file).parent_path());
  write_text(file, j.dump(2) + "\n");
  spdlog::info("wrote {}", file);
}

// ---- trim -----------------------------------------------------------------

struct TrimCmd {
  ScenarioArgs s;
  std::string json;
};

int run_trim(const TrimCmd& a) {
  const Scenario sc = load(a.s, true);
  fmt::print("{}\n{}", sc.title, format_trim(*sc.trim));
  nlohmann::json j = *sc.trim;
  write_json(a.json, j);
  return 0;
}

// ---- linearize ------------------------------------------------------------

struct LinearizeCmd {
  ScenarioArgs s;
  std::string out;
};

// A trim setting on the command line asks for a trim even without [aircraft]
// (which the loader then refuses with its message).
bool wants_trim(const ScenarioArgs& a) {
  const TrimArgs& t = a.trim;
  return scenario_config(a).has("aircraft") || !t.speed.empty() || !t.alt.empty() ||
         !t.gamma.empty() || !t.bank.empty() || !t.turn_rate.empty();
}

int run_linearize(const LinearizeCmd& a) {
  const bool has_aircraft = wants_trim(a.s);
  Scenario sc = load(a.s, has_aircraft);
  const fs::path out = a.out.empty() ? fs::path("runs") / (fs::path(a.s.scenario).stem().string() + "_linear") : fs::path(a.out);
  fs::create_directories(out);
  nlohmann::json j;
  std::string text = sc.title + "\n\n";
  const std::string header = fmt::format("Linear model of {} ({}), made by `pheagle linearize`.", sc.title, a.s.scenario);

  if (has_aircraft) {
    const SixDofModel& model = aircraft_model(sc, a.s.scenario);
    const TrimResult& t = *sc.trim;
    const LinearModel full = linearize_sixdof(model, t);
    const Partitions p = partition_sixdof(full, t);
    const FlightCondition fc{std::hypot(t.state[rb::kU], t.state[rb::kW]), t.inputs.density_slugft3,
                             t.theta_rad - t.alpha_rad, t.alpha_rad, t.inputs.elevator_rad};
    const DimensionalDerivatives d = dimensional_derivatives(model, fc);
    text += format_trim(t) + "\n";
    text += format_linear_model(full, "6-DOF, 12 states (body axes), numerical") + "\n";
    const std::pair<const char*, const LinearModel*> numeric[] = {
        {"longitudinal_uwqt", &p.longitudinal_uwqt}, {"longitudinal_uatq", &p.longitudinal_uatq},
        {"lateral_bprp", &p.lateral_bprp}, {"lateral_bpppr", &p.lateral_bpppr}};
    for (const auto& [name, m] : numeric) text += format_linear_model(*m, std::string("6-DOF ") + name + ", numerical") + "\n";
    text += format_derivatives(d, t.phi_rad) + "\n";
    const LinearModel ana[] = {archangel_longitudinal_uwqt(d), archangel_longitudinal_uatq(d),
                               archangel_lateral_bprp(d), archangel_lateral_bpppr(d)};
    const char* ana_names[] = {"archangel_longitudinal_uwqt", "archangel_longitudinal_uatq",
                               "archangel_lateral_bprp", "archangel_lateral_bpppr"};
    for (int i = 0; i < 4; ++i) text += format_linear_model(ana[i], std::string(ana_names[i]) + ", analytic") + "\n";

    write_text(out / "sixdof_12.toml", state_space_toml(full, header));
    for (const auto& [name, m] : numeric) write_text(out / (std::string(name) + ".toml"), state_space_toml(*m, header));
    for (int i = 0; i < 4; ++i) write_text(out / (std::string(ana_names[i]) + ".toml"), state_space_toml(ana[i], header));
    j["trim"] = t;
    j["sixdof_12"] = full;
    for (const auto& [name, m] : numeric) j[name] = *m;
    j["dimensional_derivatives"] = d;
    for (int i = 0; i < 4; ++i) j[ana_names[i]] = ana[i];
  }

  // Any diagram: the scenario as built, about its initial state.
  Simulation sim(std::move(sc.diagram), sc.solver);
  sim.initialize();
  const Diagram& dg = sim.diagram();
  // Inputs: the scenario's own sources (default controls included) that can
  // be perturbed; outputs: its recorded scalar signals.
  std::vector<DiagramInput> inputs;
  {
    const Config cfg_inputs = sc.config.table("inputs");
    std::vector<std::string> names = cfg_inputs.keys();
    if (dg.find_block("aircraft"))
      for (const char* c : {"elevator", "aileron", "rudder", "throttle"})
        if (!cfg_inputs.has(c)) names.push_back(c);
    for (const auto& n : names) {
      const Block* b = dg.find_block(n);
      if (!b || b->perturbation_param() < 0) continue;
      const std::string unit = b->outputs().empty() ? "" : b->outputs()[0].unit;
      inputs.push_back({n, unit == "rad" ? n + "_rad" : n});
    }
  }
  std::vector<std::string> outputs;
  for (const auto& c : sc.record.columns)
    if (dg.find_signal_or_input(c.signal).size == 1) outputs.push_back(c.signal);
  const DiagramLinearization dl = linearize_diagram(sim.diagram(), sim.context(), inputs, outputs, 0.0);
  text += format_linear_model(dl.model, "The scenario's diagram, numerical (about its initial state)") + "\n";
  write_text(out / "diagram.toml", state_space_toml(dl.model, header));
  j["diagram"] = dl.model;
  write_text(out / "linear.txt", text);
  write_json((out / "linearize.json").string(), j);
  fmt::print("{}", text);
  spdlog::info("wrote the models to {} (state_space block tables: [blocks.NAME] + a file's keys)", out.string());
  return 0;
}

// ---- modes ----------------------------------------------------------------

struct ModesCmd {
  ScenarioArgs s;
  std::string cls = "I", phase = "B", json, plot;
};

// DIR/NAME.png and DIR/NAME.svg of a pole map.
void write_pole_map(const std::string& dir, const std::string& name, const PoleMapPlot& p) {
  fs::create_directories(dir);
  for (const char* ext : {".png", ".svg"}) plot_pole_map(p, fs::path(dir) / (name + ext));
  spdlog::info("wrote {}", (fs::path(dir) / (name + ".png|.svg")).string());
}

std::string mode_line(const Mode& m) {
  std::string roots;
  for (const auto& r : m.roots) roots += fmt::format("{}{:.5g}{:+.5g}j", roots.empty() ? "" : ", ", r.real(), r.imag());
  return fmt::format("  {:<14} wn {:>9.5g} rad/s  zeta {:>9.5g}  tau {:>9.5g} s  period {:>9.5g} s  [{}]\n",
                     to_string(m.kind), m.wn_radps, m.zeta, m.tau_s, m.period_s, roots);
}

int run_modes(const ModesCmd& a) {
  const AircraftClass cls = parse_aircraft_class(a.cls);
  const FlightPhase phase = parse_flight_phase(a.phase);
  const bool has_aircraft = wants_trim(a.s);
  Scenario sc = load(a.s, has_aircraft);
  nlohmann::json j;
  if (has_aircraft) {
    const SixDofModel& model = aircraft_model(sc, a.s.scenario);
    const TrimResult& t = *sc.trim;
    const LinearModel full = linearize_sixdof(model, t);
    // Without north, east, down and psi: pure integrators here (density is
    // held), whose large eigenvector components would hide the spiral.
    const LinearModel body8 = select_states(
        full, {"u_fps", "v_fps", "w_fps", "p_radps", "q_radps", "r_radps", "phi_rad", "theta_rad"}, {});
    // [u w q theta], [v p r phi]; velocities over V0 so they compare as angles.
    const double per_v0 = 1.0 / std::hypot(t.state[rb::kU], t.state[rb::kW]);
    const StateSplit split{{0, 2, 4, 7}, {1, 3, 5, 6}, {per_v0, per_v0, per_v0, 1, 1, 1, 1, 1}};
    const FullModes fm = classify_modes(body8.A, split);
    const Partitions p = partition_sixdof(full, t);
    // n/alpha = -Z_alpha / g = -V0 Zw / g (g per rad).
    const double v0 = std::hypot(t.state[rb::kU], t.state[rb::kW]);
    const double n_alpha = -v0 * p.longitudinal_uwqt.A(1, 1) / model.g_fps2;
    const HandlingQualities hq = assess_handling_qualities(fm.longitudinal, fm.lateral, cls, phase, n_alpha);
    fmt::print("{}: modes of the 6-DOF linearized about trim ({:.6g} ft/s, {:.6g} ft)\nLongitudinal\n", sc.title, v0,
               -t.state[rb::kDown]);
    for (const auto& m : fm.longitudinal.modes) fmt::print("{}", mode_line(m));
    fmt::print("Lateral-directional\n");
    for (const auto& m : fm.lateral.modes) fmt::print("{}", mode_line(m));
    fmt::print("MIL-F-8785C, class {}, flight phase category {} (n/alpha {:.4g} g/rad)\n", to_string(cls),
               to_string(phase), n_alpha);
    for (const auto& r : hq.ratings)
      fmt::print("  {:<24} {:>10.5g} {:<10} Level {}   (Level 1: {})\n", r.criterion, r.value, r.units,
                 r.level == 4 ? std::string("worse than 3") : std::to_string(r.level), r.level1_bound);
    fmt::print("Worst: Level {}\n", hq.worst_level);
    j["trim"] = t;
    j["modes"] = fm;
    j["handling_qualities"] = hq;
    if (!a.plot.empty()) {
      const std::string at = fmt::format("{:.4g} ft/s, {:.4g} ft", v0, -t.state[rb::kDown]);
      // Titled by the scenario (what a class reads), not its file name.
      const std::string name = sc.title.empty() ? fs::path(a.s.scenario).stem().string() : sc.title;
      write_pole_map(a.plot, "poles_longitudinal", pole_map(name + " | longitudinal modes, " + at, fm.longitudinal));
      write_pole_map(a.plot, "poles_lateral", pole_map(name + " | lateral modes, " + at, fm.lateral));
    }
  } else {
    Simulation sim(std::move(sc.diagram), sc.solver);
    sim.initialize();
    const LinearModel m = linearize_diagram(sim.diagram(), sim.context(), {}, {}).model;
    ModeSet set;
    for (const auto& r : eigenvalues(m.A)) {
      if (r.imag() < 0) continue;
      set.modes.push_back(describe_roots(ModeKind::Other, r.imag() > 0 ? std::vector{r, std::conj(r)} : std::vector{r}));
    }
    fmt::print("{}: eigenvalues of the diagram ({} states) about its initial state\n", sc.title, m.A.rows());
    for (const auto& md : set.modes) fmt::print("{}", mode_line(md));
    j["modes"] = set;
    if (!a.plot.empty())
      write_pole_map(a.plot, "poles", pole_map("Poles: " + fs::path(a.s.scenario).stem().string(), set));
  }
  write_json(a.json, j);
  return 0;
}

// ---- sweep and identify ---------------------------------------------------

void write_identification(const fs::path& out, const std::string& title, const std::string& in_name,
                          const std::string& out_name, const std::vector<double>& u, const std::vector<double>& y,
                          double dt, const Identification& id, const IdentifyOptions& opt,
                          const SweepDefinition* sweep) {
  fs::create_directories(out);
  export_channels(out / "channels", {{in_name, u}, {out_name, y}});
  const LowOrderTf& m = id.fit.model;
  fmt::print("{}: {} / {} identified from {} samples at dt {:g} s\n", title, out_name, in_name, u.size(), dt);
  fmt::print("  fit ({}), cost J = {:.4g} over {} points, {:.3g}..{:.3g} rad/s\n", to_string(m.kind), id.fit.cost,
             id.fit.points, id.fit.band_lo_radps, id.fit.band_hi_radps);
  fmt::print("  gain K {:.6g}", m.gain);
  if (m.kind == TfModelKind::FirstOrder) fmt::print(", T {:.6g} s", m.t_s);
  if (m.kind == TfModelKind::SecondOrderZero) fmt::print(", T_theta2 {:.6g} s", m.t_theta2_s);
  if (m.kind == TfModelKind::SecondOrder || m.kind == TfModelKind::SecondOrderZero) {
    fmt::print(", wn {:.6g} rad/s, zeta {:.6g}", m.wn_radps, m.zeta);
  }
  if (m.delay_s > 0) fmt::print(", delay {:.4g} s", m.delay_s);
  fmt::print("\n");
  for (const std::string& w : fit_quality_warnings(id, opt.fit, opt.w_lo_radps, opt.w_hi_radps)) {
    spdlog::warn("{}", w);
  }
  nlohmann::json j{{"input", in_name}, {"output", out_name}, {"dt_s", dt}, {"samples", u.size()},
                   {"response", id.response}, {"fit", id.fit}};
  if (sweep) j["sweep"] = *sweep;
  write_json((out / "identify.json").string(), j);
  const BodePlot bode = bode_plot(title + ": " + out_name + " / " + in_name, id.response, &id.fit.model);
  plot_bode(bode, out / "bode.png");
  plot_bode(bode, out / "bode.svg");
  // A flyable model: a transfer_function block (the delay, if fitted, needs a
  // transport_delay block in front: noted in the file).
  auto list = [](const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.17g}", i ? ", " : "", v[i]);
    return s + "]";
  };
  std::string toml = fmt::format(
      "# {} / {} identified by pheagle ({}), cost J = {:.4g}\n# Parameters of a transfer_function block: "
      "[blocks.NAME] + these keys + inputs = {{ u = \"...\" }}\n",
      out_name, in_name, title, id.fit.cost);
  if (m.delay_s > 0) toml += fmt::format("# fitted delay {:.6g} s: put a transport_delay block before u\n", m.delay_s);
  toml += "type = \"transfer_function\"\n";
  toml += "num = " + list(m.numerator()) + "\n";
  toml += "den = " + list(m.denominator()) + "\n";
  write_text(out / "identified_model.toml", toml);
  spdlog::info("wrote channels/, identify.json, bode.png, bode.svg, identified_model.toml to {}", out.string());
}

// Every number of the sweep is read with its unit ("1 deg", "2 Hz", "1 min");
// a bare number is in the unit the option's help names.
struct SweepCmd {
  ScenarioArgs s;
  std::string control = "elevator", output, out, fit = "second";
  std::string w0 = "0.2 rad/s", w1 = "12 rad/s", duration = "60 s", dt = "0.02 s", amplitude,
              lead_in = "0 s", lead_out = "5 s";
  bool fit_delay = false;
};

SweepDefinition sweep_definition(const SweepCmd& a, bool input_is_angle) {
  SweepDefinition d;
  d.w0_radps = parse_option_quantity(a.w0, "rad/s", "--w0");
  d.w1_radps = parse_option_quantity(a.w1, "rad/s", "--w1");
  d.duration_s = parse_option_quantity(a.duration, "s", "--duration");
  d.dt_s = parse_option_quantity(a.dt, "s", "--dt");
  d.lead_in_s = parse_option_quantity(a.lead_in, "s", "--lead-in");
  d.lead_out_s = parse_option_quantity(a.lead_out, "s", "--lead-out");
  const bool angle = input_is_angle || a.control == "elevator" || a.control == "aileron" || a.control == "rudder";
  if (!a.amplitude.empty()) {
    d.amplitude = parse_option_quantity(a.amplitude, angle ? "rad" : "1", "--amplitude");
  } else if (const auto def = default_sweep_amplitude(a.control, input_is_angle)) {
    d.amplitude = *def;
  } else {
    throw InputError(SourcePlace{"--amplitude", 0, 0}, "sweep amplitude of input '" + a.control + "'",
                     "a value in the input's unit (a free input without an angle unit has no default)", "none");
  }
  d.validate();
  return d;
}

// "q_radps" -> "aircraft.q_radps" when the diagram has an aircraft, else the
// unique block with that output; "block.port" as written.
std::string resolve_output(const Diagram& d, const std::string& name, const std::string& file,
                           const char* option = "--output") {
  if (name.find('.') != std::string::npos) {
    d.find_signal_or_input(name);
    return name;
  }
  std::vector<std::string> hits;
  for (const auto& s : d.signal_names())
    if (s.size() > name.size() && s.compare(s.size() - name.size() - 1, std::string::npos, "." + name) == 0)
      hits.push_back(s);
  for (const auto& h : hits)
    if (h == "aircraft." + name) return h;
  if (hits.size() == 1) return hits[0];
  throw InputError(SourcePlace{file, 0, 0}, option, "a signal \"block.port\" or a port name found once",
                   fmt::format("'{}' ({} matches)", name, hits.size()));
}

int run_sweep(const SweepCmd& a) {
  const Config file = Config::load_file(a.s.scenario);
  const bool has_aircraft = file.has("aircraft");
  const bool is_control = a.control == "elevator" || a.control == "aileron" || a.control == "rudder" || a.control == "throttle";
  const Config old = file.table("inputs").table(a.control);
  if (!is_control && !file.table("inputs").has(a.control))
    throw InputError(SourcePlace{"--control", 0, 0}, "swept control",
                     "a control (elevator aileron rudder throttle) or an [inputs] entry of " + a.s.scenario,
                     "'" + a.control + "'");
  const bool input_is_angle =
      old.has("unit") && convert_units(1.0, old.string("unit"), "rad").has_value();
  const SweepDefinition sweep = sweep_definition(a, input_is_angle);
  // The chirp replaces the control's input; unit kept for free inputs.
  std::string chirp = fmt::format(
      "{{ type = \"chirp\", start_s = {:.17g}, duration_s = {:.17g}, w0_radps = {:.17g}, w1_radps = {:.17g}, "
      "amplitude = {:.17g}, sweep = \"{}\"",
      sweep.lead_in_s, sweep.duration_s, sweep.w0_radps, sweep.w1_radps, sweep.amplitude,
      sweep.shape == SweepShape::Linear ? "linear" : "log");
  if (old.has("unit")) chirp += ", unit = \"" + old.string("unit") + "\"";
  chirp += " }";
  ScenarioArgs s = a.s;
  s.sets.push_back("inputs." + a.control + "=" + chirp);
  Scenario sc = load(s, wants_trim(a.s));
  const double dt = sc.dt_s;
  const double ratio = sweep.dt_s / dt;
  const long every = std::fabs(ratio) < 1e9 ? std::lround(ratio) : 0;  // NaN and huge: refused below
  if (every < 1 || std::abs(ratio - static_cast<double>(every)) > 1e-9)
    throw InputError(SourcePlace{"--dt", 0, 0}, "sweep sample interval",
                     fmt::format("a multiple of the scenario's step {:g} s", dt), fmt::format("{:g} s", sweep.dt_s));
  std::string out_name = a.output;
  if (out_name.empty()) {
    if (!has_aircraft)
      throw InputError(SourcePlace{"--output", 0, 0}, "swept response", "a signal (block.port): this scenario has no aircraft",
                       "nothing");
    out_name = a.control == "elevator" ? "q_radps" : a.control == "aileron" ? "p_radps" : a.control == "rudder" ? "r_radps" : "u_fps";
  }
  Simulation sim(std::move(sc.diagram), sc.solver);
  sim.initialize();
  const std::string out_sig = resolve_output(sim.diagram(), out_name, a.s.scenario);
  const SignalRef u_ref = sim.signal(a.control + ".y");
  const SignalRef y_ref = sim.signal_or_input(out_sig);
  const size_t n = sweep.sample_count();
  std::vector<double> u, y;
  u.reserve(n);
  y.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    if (k > 0)
      for (long i = 0; i < every; ++i)
        if (!sim.step())
          throw InputError(SourcePlace{a.s.scenario, 0, 0}, "sweep", "a run that stays finite",
                           fmt::format("a state that went NaN at t = {:.3f} s (amplitude too large?)", sim.time_s()));
    u.push_back(u_ref.data[0]);
    y.push_back(y_ref.data[0]);
  }
  IdentifyOptions opt;
  opt.w_lo_radps = sweep.w0_radps;
  opt.w_hi_radps = sweep.w1_radps;
  opt.fit.kind = parse_tf_model_kind(a.fit);
  opt.fit.fit_delay = a.fit_delay;
  const Identification id = identify(u, y, sweep.dt_s, opt);
  const fs::path out = a.out.empty() ? fs::path("runs") / (fs::path(a.s.scenario).stem().string() + "_sweep") : fs::path(a.out);
  std::string port = out_sig.rfind("aircraft.", 0) == 0 ? out_sig.substr(9) : out_sig;
  for (char& ch : port)
    if (ch == '.' || ch == '[' || ch == ']') ch = '_';
  // Titled by the scenario (what a class reads), not its file name.
  const std::string title = sc.title.empty() ? fs::path(a.s.scenario).stem().string() : sc.title;
  write_identification(out, title, a.control, port, u, y, sweep.dt_s, id, opt, &sweep);
  return 0;
}

struct IdentifyCmd {
  std::string csv, input, output, time = "time_s", out, fit = "second";
  std::string w0 = "0.2 rad/s", w1 = "12 rad/s";
  bool fit_delay = false;
};

int run_identify(const IdentifyCmd& a) {
  const CsvSeries u = load_csv_series(a.csv, a.time, a.input, "");
  const CsvSeries y = load_csv_series(a.csv, a.time, a.output, "");
  if (u.t_s.size() < 16)
    throw InputError(SourcePlace{a.csv, 0, 0}, "record", "at least 16 rows", std::to_string(u.t_s.size()) + " rows");
  const double dt = (u.t_s.back() - u.t_s.front()) / static_cast<double>(u.t_s.size() - 1);
  for (size_t i = 1; i < u.t_s.size(); ++i)
    if (std::abs(u.t_s[i] - u.t_s[i - 1] - dt) > 1e-6 * std::max(1.0, dt) + 1e-9)
      throw InputError(SourcePlace{a.csv, static_cast<int>(i + 2), 0}, "column " + a.time,
                       fmt::format("evenly spaced samples (dt {:g} s)", dt),
                       fmt::format("a step of {:g} s", u.t_s[i] - u.t_s[i - 1]));
  IdentifyOptions opt;
  opt.w_lo_radps = parse_option_quantity(a.w0, "rad/s", "--w0");
  opt.w_hi_radps = parse_option_quantity(a.w1, "rad/s", "--w1");
  opt.fit.kind = parse_tf_model_kind(a.fit);
  opt.fit.fit_delay = a.fit_delay;
  const Identification id = identify(u.y, y.y, dt, opt);
  const fs::path out = a.out.empty() ? fs::path("runs") / (fs::path(a.csv).stem().string() + "_identify") : fs::path(a.out);
  write_identification(out, fs::path(a.csv).filename().string(), a.input, a.output, u.y, y.y, dt, id, opt, nullptr);
  return 0;
}

// ---- rootlocus --------------------------------------------------------------

struct RootLocusCmd {
  ScenarioArgs s;
  std::string from, to = "elevator", gains, out;
  std::vector<double> at;
};

// "k0:k1:n" -> n gains evenly spaced from k0 to k1.
std::vector<double> parse_gains(const std::string& text) {
  auto bad = [&] {
    return InputError(SourcePlace{"--gains", 0, 0}, "gains", "k0:k1:n (n >= 2 evenly spaced gains, k0 != k1)",
                      "'" + text + "'");
  };
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  if (parts.size() != 3) throw bad();
  double v[3];
  for (int i = 0; i < 3; ++i) {
    size_t used = 0;
    try {
      v[i] = std::stod(parts[size_t(i)], &used);
    } catch (const std::exception&) {
      throw bad();
    }
    if (used != parts[size_t(i)].size() || !std::isfinite(v[i])) throw bad();
  }
  const long n = std::fabs(v[2]) <= 100000 ? std::lround(v[2]) : 0;  // beyond: refused below, not converted
  if (v[2] != double(n) || n < 2 || n > 100000 || v[0] == v[1]) throw bad();
  std::vector<double> g(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) g[size_t(i)] = v[0] + (v[1] - v[0]) * double(i) / double(n - 1);
  return g;
}

nlohmann::json complex_list(const std::vector<std::complex<double>>& z) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : z) j.push_back({c.real(), c.imag()});
  return j;
}

std::string roots_text(const std::vector<std::complex<double>>& z) {
  std::string s;
  for (const auto& c : z) s += fmt::format("{}{:.6g}{:+.6g}j", s.empty() ? "" : ", ", c.real(), c.imag());
  return s;
}

// The loop u = u0 - k y is closed around the diagram linearized about its
// initial state (the trim, for an aircraft): x' = A x + B u, y = C x, so the
// closed-loop poles are the eigenvalues of A - k B C (analysis/root_locus.h).
int run_root_locus(const RootLocusCmd& a) {
  const std::vector<double> gains = parse_gains(a.gains);
  Scenario sc = load(a.s, wants_trim(a.s));
  Simulation sim(std::move(sc.diagram), sc.solver);
  sim.initialize();
  const Diagram& dg = sim.diagram();
  const Block* src = dg.find_block(a.to);
  if (!src || src->perturbation_param() < 0)
    throw InputError(SourcePlace{a.s.scenario, 0, 0}, "--to",
                     "a source block of the scenario (elevator, aileron, rudder, throttle or an [inputs] name) "
                     "with an offset or value",
                     "'" + a.to + "'");
  const std::string y = resolve_output(dg, a.from, a.s.scenario, "--from");
  const LinearModel m = linearize_diagram(dg, sim.context(), {{a.to, a.to}}, {y}, 0.0).model;
  const double d = m.D(0, 0);
  if (std::abs(d) > 1e-9)
    throw InputError(SourcePlace{a.s.scenario, 0, 0}, "loop " + y + " -> " + a.to,
                     "no direct feedthrough (D = 0), so that u = -k y closes without an algebraic loop",
                     fmt::format("D = {:.6g}", d));
  const auto branches = root_locus(m.A, m.B, m.C, gains);
  const auto open = eigenvalues(m.A);
  // The --at gains and the end of the range farther from 0.
  std::vector<double> at = a.at;
  const double far = std::abs(gains.front()) > std::abs(gains.back()) ? gains.front() : gains.back();
  at.push_back(far);

  const std::string stem = fs::path(a.s.scenario).stem().string();
  fmt::print("{}: root locus of the loop {} = -k {} about the initial state ({} states)\n", sc.title, a.to, y,
             m.A.rows());
  fmt::print("  open loop (k = 0): {}\n", roots_text(open));
  nlohmann::json j{{"scenario", a.s.scenario}, {"from", y}, {"to", a.to}, {"feedback", "u = u0 - k y"},
                   {"gains", gains}, {"open_loop_poles", complex_list(open)}, {"model", m}};
  j["branches"] = nlohmann::json::array();
  for (const auto& b : branches) j["branches"].push_back(complex_list(b));
  j["at"] = nlohmann::json::array();

  PoleMapPlot p;
  // Titles run off the page beyond ~50 characters.
  const std::string y_short = y.rfind("aircraft.", 0) == 0 ? y.substr(9) : y;
  p.title = fmt::format("root locus, {} = -k {}", a.to, y_short);
  p.title = p.title.size() + stem.size() < 50 ? stem + ": " + p.title : "R" + p.title.substr(1);
  p.pole_sets.push_back({"open loop (k = 0)", open, false});
  const std::string locus_label = fmt::format("closed loop, k {:g} to {:g}", gains.front(), gains.back());
  for (const auto& b : branches) p.loci.push_back({locus_label, b});
  for (double k : at) {
    const auto poles = eigenvalues(m.A - k * m.B * m.C);
    fmt::print("  k = {:g}: {}\n", k, roots_text(poles));
    j["at"].push_back({{"gain", k}, {"poles", complex_list(poles)}});
    if (k != 0.0) p.pole_sets.push_back({fmt::format("k = {:g}", k), poles, false});
  }
  const fs::path out = a.out.empty() ? fs::path("runs") / (stem + "_rootlocus") : fs::path(a.out);
  fs::create_directories(out);
  write_json((out / "root_locus.json").string(), j);
  write_pole_map(out.string(), "root_locus", p);
  return 0;
}

}  // namespace

// ---- run --plot -------------------------------------------------------------

// The standard figures of a run from its CSV (analysis/run_figures.h), titled
// with the scenario's title.
int write_run_plots(const fs::path& csv, const fs::path& out_dir, const std::string& title) {
  std::ifstream f(csv);
  std::string header;
  if (!f || !std::getline(f, header))
    throw InputError(SourcePlace{csv.string(), 0, 0}, "recording", "a CSV with a header", "nothing to read");
  std::vector<std::string> cols;
  {
    std::stringstream hs(header);
    for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  }
  std::map<std::string, std::vector<double>> data;
  for (std::string line; std::getline(f, line);) {
    std::stringstream ls(line);
    size_t i = 0;
    for (std::string cell; std::getline(ls, cell, ',') && i < cols.size(); ++i) data[cols[i]].push_back(std::stod(cell));
  }
  if (!data.count("time_s")) throw InputError(SourcePlace{csv.string(), 1, 0}, "recording", "a time_s column", header);
  for (const RunFigure& fig : run_figures(title, cols, data)) {
    plot_time_histories(fig.plot, out_dir / (fig.name + ".png"), fig.size);
    plot_time_histories(fig.plot, out_dir / (fig.name + ".svg"), fig.size);
    spdlog::info("plotted {}", (out_dir / (fig.name + ".png")).string());
  }
  return 0;
}

void add_analysis_commands(CLI::App& app, std::function<int()>& action) {
  {
    auto a = std::make_shared<TrimCmd>();
    auto* c = app.add_subcommand("trim", "Trim the scenario's aircraft: straight and level, climb/descent, coordinated turn");
    add_scenario_options(c, a->s, true);
    c->add_option("--json", a->json, "Also write the result as JSON to this file");
    c->callback([&action, a] { action = [a] { return run_trim(*a); }; });
  }
  {
    auto a = std::make_shared<LinearizeCmd>();
    auto* c = app.add_subcommand("linearize",
                                 "A, B, C, D about trim: 6-DOF (numerical, Archangel analytic) and the whole diagram");
    add_scenario_options(c, a->s, true);
    c->add_option("--out", a->out, "Output folder (default runs/<scenario>_linear): linear.txt, *.toml state_space blocks, linearize.json");
    c->callback([&action, a] { action = [a] { return run_linearize(*a); }; });
  }
  {
    auto a = std::make_shared<ModesCmd>();
    auto* c = app.add_subcommand("modes", "Named modes (short period, phugoid, dutch roll, roll, spiral) and MIL-F-8785C levels");
    add_scenario_options(c, a->s, true);
    c->add_option("--class", a->cls, "Aircraft class: I, II (II-L), II-C, III, IV")->capture_default_str();
    c->add_option("--phase", a->phase, "Flight phase category: A, B, C")->capture_default_str();
    c->add_option("--json", a->json, "Also write modes and levels as JSON to this file");
    c->add_option("--plot", a->plot, "Also draw the pole maps (longitudinal, lateral) as PNG and SVG into this folder");
    c->callback([&action, a] { action = [a] { return run_modes(*a); }; });
  }
  {
    auto a = std::make_shared<SweepCmd>();
    auto* c = app.add_subcommand("sweep", "Chirp a control through the scenario, record, export channels, identify, Bode plot");
    add_scenario_options(c, a->s, true);
    c->add_option("--control", a->control, "The input swept: elevator, aileron, rudder, throttle or an [inputs] name")->capture_default_str();
    c->add_option("--output", a->output, "Response signal (block.port, or a port name such as q_radps)");
    c->add_option("--w0", a->w0, "Start frequency with its unit (rad/s when bare; Hz, deg/s)")->capture_default_str();
    c->add_option("--w1", a->w1, "End frequency with its unit (rad/s when bare)")->capture_default_str();
    c->add_option("--duration", a->duration, "Sweep duration with its unit (s when bare)")->capture_default_str();
    c->add_option("--dt", a->dt, "Sample interval (s when bare; a multiple of the scenario's step)")->capture_default_str();
    c->add_option("--amplitude", a->amplitude,
                  "Amplitude with its unit, e.g. \"1 deg\" (rad when bare for surfaces); default 1 deg of elevator, "
                  "2 deg of aileron or rudder, 0.05 of throttle, 1 deg of an [inputs] angle");
    c->add_option("--lead-in", a->lead_in, "Trim recorded before the sweep (s when bare)")->capture_default_str();
    c->add_option("--lead-out", a->lead_out, "Trim recorded after the sweep (s when bare)")->capture_default_str();
    c->add_option("--fit", a->fit,
                  "Model fitted: gain, first, second, second_zero (K (s + 1/T_theta2) / (s^2 + 2 zeta wn s + wn^2), "
                  "pitch rate / elevator)")->capture_default_str();
    c->add_flag("--fit-delay", a->fit_delay, "Also fit a time delay");
    c->add_option("--out", a->out, "Output folder (default runs/<scenario>_sweep)");
    c->callback([&action, a] { action = [a] { return run_sweep(*a); }; });
  }
  {
    auto a = std::make_shared<IdentifyCmd>();
    auto* c = app.add_subcommand("identify", "Frequency response and low-order fit from a recorded flight (CSV)");
    c->add_option("csv", a->csv, "Recorded flight (CSV with a header, e.g. a run.csv)")->required()->check(data_file("", "recorded flight (CSV)"));
    c->add_option("--input", a->input, "Input column, e.g. elevator_rad")->required();
    c->add_option("--output", a->output, "Output column, e.g. q_radps")->required();
    c->add_option("--time", a->time, "Time column")->capture_default_str();
    c->add_option("--w0", a->w0, "Lowest frequency of the estimate with its unit (rad/s when bare)")->capture_default_str();
    c->add_option("--w1", a->w1, "Highest frequency of the estimate with its unit (rad/s when bare)")->capture_default_str();
    c->add_option("--fit", a->fit, "Model fitted: gain, first, second, second_zero")->capture_default_str();
    c->add_flag("--fit-delay", a->fit_delay, "Also fit a time delay");
    c->add_option("--out", a->out, "Output folder (default runs/<csv name>_identify)");
    c->callback([&action, a] { action = [a] { return run_identify(*a); }; });
  }
  {
    auto a = std::make_shared<RootLocusCmd>();
    auto* c = app.add_subcommand("rootlocus",
                                 "Root locus of one loop u = u0 - k y about trim (or the initial state): PNG, SVG, JSON");
    add_scenario_options(c, a->s, true);
    c->add_option("--from", a->from, "Fed-back signal y (block.port, or a port name such as theta_rad, q_radps)")->required();
    c->add_option("--to", a->to, "Input u: a source block (elevator, aileron, rudder, throttle or an [inputs] name)")
        ->capture_default_str();
    c->add_option("--gains", a->gains, "k0:k1:n, n gains evenly spaced (negative feedback u = u0 - k y)")->required();
    c->add_option("--at", a->at, "Also print and mark the closed-loop poles at these gains")->delimiter(',');
    c->add_option("--out", a->out, "Output folder (default runs/<scenario>_rootlocus)");
    c->callback([&action, a] { action = [a] { return run_root_locus(*a); }; });
  }
}

}  // namespace pheagle::cli
