// `pheagle feel SCENARIO`: the handling-quality figures of the scenario's
// feel (stick force per g, per roll rate, per degree of sideslip, breakout,
// gradients) against the MIL-F-8785C limits for the aircraft class, and the
// feel curve of every axis (force against deflection) as PNG and SVG.
//
// Each feel_axis block is found by its type; the surface it moves and its
// gearing (rad per full travel) are measured on the built diagram: its
// position input must come from a stick_model (the simulated stick), whose
// deflection is moved by a small step in a scratch run while the aircraft's
// elevator, aileron and rudder inputs are read. The aircraft's part (surface
// per g, per roll rate, per sideslip, n/alpha) comes from the SAD
// (analysis/feel_figures.h, which also cites every limit).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>

#include "analysis/feel_figures.h"
#include "analysis/plot.h"
#include "app/scenario.h"
#include "cli/data_file_option.h"
#include "cli/subcommands.h"
#include "fdm/sixdof_block.h"
#include "sim/input_error.h"
#include "sim/simulation.h"

namespace pheagle::cli {

namespace fs = std::filesystem;
using namespace pheagle::analysis;

namespace {

struct FeelCmd {
  std::string scenario;
  std::vector<std::string> sets;
  std::string aircraft_class = "I";
  double n_limit = 3.8;
  std::string out;
};

[[noreturn]] void refuse(const std::string& file, const std::string& expected, const std::string& found) {
  throw InputError(SourcePlace{file, 0, 0}, "pheagle feel", expected, found);
}

// The surface a unit deflection of the feel's stick moves, found by moving
// the stick_model's position state in a scratch run.
void measure_gearing(const Scenario& sc, const Block& feel, FeelAxisSetting& s) {
  // The output the position input reads: the one at the same signal offset.
  const int offset = sc.diagram->find_input(feel.name() + ".position").offset;
  std::string source;
  for (const std::string& name : sc.diagram->signal_names()) {
    const Block* b = sc.diagram->find_block(name.substr(0, name.rfind('.')));
    if (b && b->type() == "stick_model" && sc.diagram->find_signal(name).offset == offset) source = name;
  }
  const Block* stick = source.empty() ? nullptr : sc.diagram->find_block(source.substr(0, source.rfind('.')));
  if (!stick || stick->type() != "stick_model")
    refuse(sc.file.string(), "feel_axis '" + feel.name() + "' fed by a stick_model (its gearing is measured by moving it)",
           "position from '" + (source.empty() ? std::string("no output") : source) + "'");
  Simulation sim(sc.diagram, SolverKind::rk4);
  sim.initialize();
  const double h = 0.01;
  const char* inputs[] = {"aircraft.elevator_rad", "aircraft.aileron_rad", "aircraft.rudder_rad"};
  const char* axes[] = {"pitch", "roll", "yaw"};
  double before[3];
  for (int i = 0; i < 3; ++i) before[i] = sim.input(inputs[i]).data[0];
  sim.x()[static_cast<std::size_t>(sc.diagram->continuous_offset(*stick))] += h;
  sim.reevaluate();
  double best = 0;
  for (int i = 0; i < 3; ++i) {
    const double g = (sim.input(inputs[i]).data[0] - before[i]) / h;
    if (std::abs(g) > std::abs(best)) {
      best = g;
      s.axis = axes[i];
    }
  }
  if (best == 0)
    refuse(sc.file.string(), "feel_axis '" + feel.name() + "' whose stick moves a control surface", "no surface moves");
  s.gearing_rad_per_travel = best;
}

FeelAxisSetting read_setting(const Scenario& sc, const Simulation& sim, const Block& b) {
  FeelAxisSetting s;
  s.block = b.name();
  auto p = [&](const char* name) { return sim.param(b.name(), name)[0]; };
  s.breakout_lbf = p("breakout_lbf");
  s.breakout_width = p("breakout_width");
  s.spring_lbf_per_travel = p("spring_lbf_per_travel");
  s.travel_in = p("travel_in");
  s.feedback_lbf_per_unit = p("feedback_lbf_per_unit");
  s.max_force_lbf = p("max_force_lbf");
  measure_gearing(sc, b, s);
  return s;
}

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.3g}", v);
}

int run_feel(const FeelCmd& a) {
  std::vector<ScenarioOverride> o;
  for (const auto& s : a.sets) o.push_back(parse_override(s));
  const Scenario sc = load_scenario(a.scenario, o);
  const auto* aircraft = dynamic_cast<const SixDofBlock*>(sc.diagram->find_block("aircraft"));
  if (!aircraft) refuse(a.scenario, "an [aircraft] (the SAD 6-DOF) the feel flies", "a diagram without one");
  const AircraftClass cls = parse_aircraft_class(a.aircraft_class);
  const ControlSensitivity sens = control_sensitivity(aircraft->model().sad, aircraft->model().g_fps2);
  Simulation sim(sc.diagram, SolverKind::rk4);
  sim.initialize();

  fmt::print("{}\nClass {}, nL = {:.2f}, n/alpha = {:.2f} g/rad; from the SAD: {:.3f} deg of elevator per g,\n"
             "{:.3f} deg of aileron per deg/s of roll rate, {:.3f} deg of rudder per deg of sideslip.\n",
             sc.title, to_string(cls), a.n_limit, sens.n_per_alpha_g_per_rad, sens.elevator_per_g_rad * 57.29578,
             sens.aileron_per_roll_rate_s, sens.rudder_per_sideslip);
  int found = 0, outside = 0;
  const fs::path out = a.out.empty() ? fs::path("runs") / (fs::path(a.scenario).stem().string() + "_feel") : fs::path(a.out);
  TimeHistoryPlot curves{"Feel curves: " + sc.title, "deflection from trim (in)", {}};
  for (const auto& blk : sc.diagram->blocks()) {
    if (blk->type() != "feel_axis") continue;
    ++found;
    const FeelAxisSetting s = read_setting(sc, sim, *blk);
    const FeelFigures f = feel_figures(s, sens, cls, a.n_limit);
    fmt::print("\n{} ({}, gearing {:.3f} rad per full travel, {} in)\n", s.block, s.axis, s.gearing_rad_per_travel,
               number(s.travel_in));
    for (const Limit& l : f.figures) {
      const bool rated = std::isfinite(l.min) || std::isfinite(l.max);
      if (rated && !l.within()) ++outside;
      fmt::print("  {:<32} {:>8} {:<12} {}{}\n", l.name, number(l.value), l.unit,
                 rated ? fmt::format("Level 1 {}..{}: {} ", number(l.min), number(l.max), l.within() ? "within" : "OUTSIDE")
                       : "",
                 l.source + (l.confirmed ? "" : " [limit not confirmed by a source at hand]"));
    }
    const FeelCurve c = feel_curve(s);
    curves.panels.push_back({s.block + " pilot force (lbf)", {{s.axis, c.deflection_in, c.force_lbf}}});
  }
  if (found == 0) refuse(a.scenario, "a scenario with a feel_axis block", "none");
  fs::create_directories(out);
  plot_time_histories(curves, out / "feel_curves.png");
  plot_time_histories(curves, out / "feel_curves.svg");
  spdlog::info("wrote {} and .svg", (out / "feel_curves.png").string());
  fmt::print("\n{} figure(s) outside their Level 1 band.\n", outside);
  return 0;
}

}  // namespace

void add_feel_command(CLI::App& app, std::function<int()>& action) {
  auto a = std::make_shared<FeelCmd>();
  auto* c = app.add_subcommand("feel", "Handling-quality figures of the scenario's feel against MIL-F-8785C, and its feel curves");
  c->add_option("scenario", a->scenario, "Scenario file (TOML; a shipped one by name)")->required()->transform(data_file("scenarios", "scenario file"));
  c->add_option("--set", a->sets, "Override a scenario key");
  c->add_option("--class", a->aircraft_class, "Aircraft class: I, II-L, II-C, III, IV (default I)");
  c->add_option("--n-limit", a->n_limit, "Limit load factor nL, g (default 3.8)")->check(CLI::Range(1.5, 15.0));
  c->add_option("--out", a->out, "Folder for feel_curves.png/.svg (default runs/<scenario>_feel)");
  c->callback([a, &action] { action = [a] { return run_feel(*a); }; });
}

}  // namespace pheagle::cli
