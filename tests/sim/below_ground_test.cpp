// A 6-DOF with no gear that goes below the ground (issue 15, item 1): the
// run stops at the first step the c.g. is below 0 ft and says so, through
// the crash path (OutputMeaning::crashed_flag, sim/crash_watch.h) that `run`,
// batch and the fly session share; `[sim] stop_below_ground = false` flies on.
// The reference for "the first step below the ground" is the same flight
// flown on with the watch told not to stop, read from its own altitude.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "app/flight_session.h"
#include "app/scenario.h"
#include "sim/executive.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

// The shipped aileron step as it was before issue 15: from the SAD's 2.153
// ft, no gear, into a spiral that reached -3126 ft by 30 s.
std::string aileron_step_at_sad_altitude(bool stop) {
  return std::string("[sim]\nduration_s = 30\nstop_below_ground = ") + (stop ? "true" : "false") +
         "\n[aircraft]\nsad = \"navion.sad\"\n"
         "[inputs]\naileron = { type = \"step\", at_s = 1, amplitude = \"2 deg\" }\n";
}

struct AltitudeLog : StepObserver {
  explicit AltitudeLog(const Simulation& sim) : alt(sim.signal("aircraft.alt_ft").data) {}
  void on_step(const Simulation& sim) override {
    t_s.push_back(sim.time_s());
    alt_ft.push_back(*alt);
  }
  const double* alt;
  std::vector<double> t_s, alt_ft;
};

struct Flown {
  RunReport report;
  AltitudeLog log;
};

Flown fly(bool stop) {
  Scenario s = load_scenario_text(aileron_step_at_sad_altitude(stop), "aileron_step.toml", ".");
  EXPECT_EQ(s.stop_below_ground, stop);
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  Flown f{{}, AltitudeLog(sim)};
  StepObserver* obs[] = {&f.log};
  RunOptions o;
  o.duration_s = 30;
  o.stop_on_crash = s.stop_below_ground;
  const std::atomic<int> no_stop{0};
  f.report = run_simulation(sim, obs, o, no_stop);
  return f;
}

TEST(BelowGround, RunStopsAtTheFirstStepBelowTheGroundAndSaysWhereAndWhen) {
  const Flown on = fly(false);
  // The reference: the first step of the free flight below 0 ft.
  size_t first_below = 0;
  while (first_below < on.log.alt_ft.size() && on.log.alt_ft[first_below] >= 0) ++first_below;
  ASSERT_LT(first_below, on.log.alt_ft.size()) << "the spiral from 2.153 ft must reach the ground in 30 s";
  ASSERT_GT(first_below, 100u);  // not at the start: the step comes at 1 s

  const Flown stopped = fly(true);
  EXPECT_TRUE(stopped.report.stopped_by_crash);
  EXPECT_FALSE(stopped.report.frozen);
  ASSERT_EQ(stopped.log.alt_ft.size(), first_below + 1) << "observed up to and including the step below the ground";
  EXPECT_LT(stopped.log.alt_ft.back(), 0.0);
  EXPECT_DOUBLE_EQ(stopped.log.alt_ft.back(), on.log.alt_ft[first_below]);  // the same flight, bit for bit
  EXPECT_NEAR(stopped.report.sim_time_s, on.log.t_s[first_below], 1e-9);
  const std::string& why = stopped.report.crash_reason;
  EXPECT_EQ(why.rfind("below ground at t = ", 0), 0u) << why;
  char t_text[32];
  std::snprintf(t_text, sizeof t_text, "t = %.3f s", on.log.t_s[first_below]);
  EXPECT_NE(why.find(t_text), std::string::npos) << why;
  char alt_text[48];
  std::snprintf(alt_text, sizeof alt_text, "alt_ft = %.6g", on.log.alt_ft[first_below]);
  EXPECT_NE(why.find(alt_text), std::string::npos) << why;
  EXPECT_NE(why.find("ground_alt_ft = 0"), std::string::npos) << why;
  EXPECT_NE(describe(stopped.report).find("STOPPED: below ground"), std::string::npos);
}

TEST(BelowGround, StopBelowGroundFalseFliesTheWholeRunAndStillSaysSo) {
  const Flown on = fly(false);
  EXPECT_FALSE(on.report.stopped_by_crash);
  EXPECT_EQ(on.report.steps, 3000);
  EXPECT_LT(on.log.alt_ft.back(), -1000.0);  // the old silent -3126 ft, now told
  EXPECT_EQ(on.report.crash_reason.rfind("below ground at t = ", 0), 0u) << on.report.crash_reason;
}

TEST(BelowGround, TheFlightSessionPausesSaysWhyAndReArmsAfterReset) {
  Scenario s = load_scenario_text(aileron_step_at_sad_altitude(true), "aileron_step.toml", ".");
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  FlightSession f(sim, s.vehicle);
  int ticks = 0;
  while (!f.stats().crashed && ticks < 3000) f.tick(), ++ticks;
  ASSERT_TRUE(f.stats().crashed);
  EXPECT_TRUE(f.paused());
  const std::string message = f.stats().message.data();
  EXPECT_EQ(message.rfind("CRASHED: below ground at t = ", 0), 0u) << message;
  EXPECT_LT(sim.signal("aircraft.alt_ft").data[0], 0.0);
  const double t_crash = sim.time_s();
  f.tick();  // paused: no step
  EXPECT_EQ(sim.time_s(), t_crash);

  f.commands().push(Command::simple(CommandKind::kReset));
  f.commands().push(Command::simple(CommandKind::kResume));
  f.tick();
  EXPECT_FALSE(f.stats().crashed) << "reset puts the latch back";
  EXPECT_GT(sim.signal("aircraft.alt_ft").data[0], 2.0);
  while (!f.stats().crashed && ticks < 6000) f.tick(), ++ticks;
  EXPECT_TRUE(f.stats().crashed) << "the same flight crashes again";
  EXPECT_NEAR(sim.time_s(), t_crash, 1e-9);
}

TEST(BelowGround, AHeadlessFlightEndsAtTheCrash) {
  Scenario s = load_scenario_text(aileron_step_at_sad_altitude(true), "aileron_step.toml", ".");
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  FlightSession f(sim, s.vehicle);
  FlightRunOptions o;
  o.realtime = false;
  o.duration_s = 30;
  o.end_on_crash = true;
  const std::atomic<int> no_stop{0};
  const FlightStats st = f.run(o, no_stop);
  EXPECT_TRUE(st.crashed);
  EXPECT_LT(st.sim_time_s, 30.0);
  EXPECT_LT(sim.signal("aircraft.alt_ft").data[0], 0.0);
}

}  // namespace
}  // namespace pheagle
