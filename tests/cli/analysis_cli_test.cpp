// The analysis commands end to end: trim, linearize (and flying its model),
// modes, sweep + identify on the thesis's C172 case, run --plot, and bad input.
#include <gtest/gtest.h>

#include "support/run_pheagle.h"
#include "support/temp_dir.h"
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

using Result = pheagle::testing::CommandResult;
Result run(const std::string& args) { return pheagle::testing::run_pheagle(args); }

std::string scenario(const std::string& name) { return pheagle::testing::shipped_scenario(name); }

fs::path temp_dir(const std::string& name) { return pheagle::testing::empty_temp_dir("analysis_cli_" + name); }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool is_png(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f && std::string(sig + 1, 3) == "PNG";
}

// Navion SAD numbers (aircraft/navion.sad), written out for independent checks.
constexpr double kCma = -0.683, kCmde = -0.923;

TEST(AnalysisCli, HelpListsTheOptions) {
  for (const auto& [cmd, opt] : {std::pair{"trim", "--turn-rate"}, std::pair{"linearize", "--out"},
                                 std::pair{"modes", "--phase"}, std::pair{"sweep", "--amplitude"},
                                 std::pair{"identify", "--output"}, std::pair{"run", "--plot"}}) {
    const Result r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.output.find(opt), std::string::npos) << cmd << " lacks " << opt;
  }
}

TEST(AnalysisCli, TrimReportsAnEquilibriumAndWritesJson) {
  const fs::path d = temp_dir("trim");
  const Result r = run("trim " + scenario("navion_trim_cruise.toml") + " --speed 140 --alt 2000 --json " +
                       (d / "trim.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Residual accelerations"), std::string::npos);
  const nlohmann::json j = read_json(d / "trim.json");
  EXPECT_NEAR(j["vt_fps"].get<double>(), 140.0, 1e-9);
  EXPECT_NEAR(j["alt_ft"].get<double>(), 2000.0, 1e-9);
  EXPECT_LT(j["max_residual"].get<double>(), 1e-8);
  // Pitch balance of the SAD (Cm1 = CmT terms = 0): Cma alpha + CmdE de = 0.
  EXPECT_NEAR(kCma * j["alpha_rad"].get<double>() + kCmde * j["elevator_rad"].get<double>(), 0.0, 1e-10);
  // Straight and level: theta = alpha.
  EXPECT_NEAR(j["theta_rad"].get<double>(), j["alpha_rad"].get<double>(), 1e-12);
}

TEST(AnalysisCli, TrimRefusesImpossibleAndContradictoryRequests) {
  Result r = run("trim " + scenario("navion_trim_cruise.toml") + " --speed 60");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no trim for 60 ft/s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("too slow"), std::string::npos) << r.output;
  r = run("trim " + scenario("navion_trim_cruise.toml") + " --speed '250 ft/s'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("above full"), std::string::npos) << r.output;
  r = run("trim " + scenario("navion_trim_cruise.toml") + " --bank '10 deg' --turn-rate '2 deg/s'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("either --bank or --turn-rate"), std::string::npos) << r.output;
  r = run("trim " + scenario("navion_trim_cruise.toml") + " --gamma 'steep'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("gamma"), std::string::npos) << r.output;
}

TEST(AnalysisCli, LinearizeWritesModelsThatFly) {
  const fs::path d = temp_dir("linearize");
  const Result r = run("linearize " + scenario("navion_trim_cruise.toml") + " --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"linear.txt", "linearize.json", "sixdof_12.toml", "longitudinal_uwqt.toml",
                        "longitudinal_uatq.toml", "lateral_bprp.toml", "lateral_bpppr.toml", "diagram.toml",
                        "archangel_longitudinal_uatq.toml", "archangel_lateral_bpppr.toml"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const nlohmann::json j = read_json(d / "linearize.json");
  // u' per theta = -g cos(gamma0) = -g in level flight (stability axes).
  const auto& lon = j["longitudinal_uwqt"];
  EXPECT_EQ(lon["state_names"][3], "theta_rad");
  EXPECT_NEAR(lon["A"][0][3].get<double>(), -32.174049, 1e-4);
  // w' per q = U0 + Zq, close to U0 = 150 ft/s (Zq = -CLq qS c/(2 m U0) ~ -4.2 ft/s).
  EXPECT_NEAR(lon["A"][1][2].get<double>(), 150.0, 6.0);
  EXPECT_LT(lon["A"][1][2].get<double>(), 150.0);
  // The diagram route sees the 6-DOF's 12 Euler states.
  EXPECT_EQ(j["diagram"]["state_names"].size(), 12u);

  // Fly the longitudinal model: an elevator step through the state_space block.
  std::ofstream(d / "fly.toml") << "[sim]\ndt_s = 0.01\nduration_s = 5\n"
                                << "[inputs]\nde = { type = \"step\", at_s = 1, amplitude = \"-1 deg\", unit = \"rad\" }\n"
                                << "[blocks.airframe]\n" << read_text(d / "longitudinal_uwqt.toml")
                                << "inputs = { elevator_rad = \"de.y\" }\n"
                                << "[record]\nsignals = [\"airframe.q_radps\", \"airframe.theta_rad\"]\n";
  const Result fly = run("run " + (d / "fly.toml").string() + " --out " + (d / "fly").string() + " -q");
  ASSERT_EQ(fly.code, 0) << fly.output;
  const std::string csv = read_text(d / "fly" / "run.csv");
  EXPECT_NE(csv.find("q_radps"), std::string::npos);
  // Nose up after an up-elevator step: the last theta is positive.
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_GT(std::stod(last.substr(last.rfind(',') + 1)), 0.005) << last;
}

TEST(AnalysisCli, ModesNearNelsonsNavion) {
  // Nelson's Navion flies at 176 ft/s at sea level (standard air): short
  // period wn 3.60 zeta 0.695, dutch roll wn 2.385, roll tau 0.119 s. Its
  // level trim needs a little more than the 6-DOF's "full" throttle.
  const fs::path d = temp_dir("modes");
  const Result r = run("modes " + scenario("navion_trim_cruise.toml") +
                       " --speed 176 --alt 0 --set trim.throttle_max=1.05 --class I --phase B --json " +
                       (d / "modes.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("short_period"), std::string::npos);
  EXPECT_NE(r.output.find("Level"), std::string::npos);
  const nlohmann::json j = read_json(d / "modes.json");
  auto find = [&](const nlohmann::json& set, const std::string& kind) {
    for (const auto& m : set)
      if (m["kind"] == kind) return m;
    ADD_FAILURE() << kind;
    return nlohmann::json();
  };
  const auto sp = find(j["modes"]["longitudinal"], "short_period");
  const auto dr = find(j["modes"]["lateral"], "dutch_roll");
  const auto ro = find(j["modes"]["lateral"], "roll");
  EXPECT_NEAR(sp["wn_radps"].get<double>(), 3.60, 0.03 * 3.60);
  EXPECT_NEAR(sp["zeta"].get<double>(), 0.695, 0.03 * 0.695);
  EXPECT_NEAR(dr["wn_radps"].get<double>(), 2.385, 0.03 * 2.385);
  EXPECT_NEAR(ro["tau_s"].get<double>(), 0.119, 0.03 * 0.119);
  EXPECT_TRUE(j.contains("handling_qualities"));
}

TEST(AnalysisCli, SweepAndIdentifyRecoverTheC172) {
  // Thesis pp. 77-81: chirp 0.2-12 rad/s over 60 s at 0.02 s on
  // 36.3271/(s^2 + 8.2998 s + 36.3271): wn 6.0272, zeta 0.68852.
  const fs::path d = temp_dir("sweep");
  const Result r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --control elevator --output pitch.y --out " +
                       (d / "sweep").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(d / "sweep" / "identify.json");
  const auto& m = j["fit"]["model"];
  EXPECT_NEAR(m["wn_radps"].get<double>(), 6.0272, 0.02 * 6.0272);
  EXPECT_NEAR(m["zeta"].get<double>(), 0.68852, 0.02 * 0.68852);
  EXPECT_NEAR(m["gain"].get<double>(), 1.0, 0.02);
  // 0..65 s at 0.02 s (60 s sweep + 5 s lead-out); one real*4 record a channel.
  EXPECT_EQ(j["samples"].get<int>(), 3251);
  EXPECT_EQ(fs::file_size(d / "sweep" / "channels" / "elevator.bin"), 4u * 3251u + 8u);
  EXPECT_TRUE(fs::exists(d / "sweep" / "channels" / "pitch_y.txt"));
  EXPECT_TRUE(is_png(d / "sweep" / "bode.png"));
  EXPECT_TRUE(fs::exists(d / "sweep" / "bode.svg"));
  // The identified model flies as a transfer_function block.
  std::ofstream(d / "fly.toml") << "[inputs]\nde = { type = \"step\", amplitude = 1 }\n[blocks.fit]\n"
                                << read_text(d / "sweep" / "identified_model.toml")
                                << "inputs = { u = \"de.y\" }\n[record]\nsignals = [\"fit.y\"]\n[sim]\nduration_s = 3\n";
  const Result fly = run("run " + (d / "fly.toml").string() + " --out " + (d / "fly").string() + " -q");
  ASSERT_EQ(fly.code, 0) << fly.output;
  const std::string csv = read_text(d / "fly" / "run.csv");
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(last.rfind(',') + 1)), 1.0, 0.02);  // unit static gain

  // The same from a recorded flight: run the chirp, identify from run.csv.
  const Result rec = run("run " + scenario("c172_pitch_sweep.toml") +
                         " --set 'inputs.elevator={ type = \"chirp\", duration_s = 60, w0_radps = 0.2, w1_radps = 12, "
                         "amplitude = 1, unit = \"rad\" }' --out " + (d / "rec").string() + " -q");
  ASSERT_EQ(rec.code, 0) << rec.output;
  const Result id = run("identify " + (d / "rec" / "run.csv").string() +
                        " --input elevator.y --output pitch.y --out " + (d / "id").string());
  ASSERT_EQ(id.code, 0) << id.output;
  const nlohmann::json j2 = read_json(d / "id" / "identify.json");
  const auto& m2 = j2["fit"]["model"];
  EXPECT_NEAR(m2["wn_radps"].get<double>(), 6.0272, 0.02 * 6.0272);
  EXPECT_NEAR(m2["zeta"].get<double>(), 0.68852, 0.02 * 0.68852);
}

// Issue 15 item 7: the default amplitude is a degree of elevator (it was 1 rad),
// options take units, and a poor fit is called so with CIFER's J > 100 rule.
TEST(AnalysisCli, SweepDefaultsUnitsAndPoorFitWarning) {
  const fs::path d = temp_dir("sweep_units");
  Result r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --output pitch.y --out " + (d / "a").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NEAR(read_json(d / "a" / "identify.json")["sweep"]["amplitude"].get<double>(), M_PI / 180.0, 1e-12);
  EXPECT_EQ(r.output.find("unacceptable"), std::string::npos) << r.output;  // a good second-order fit
  r = run("sweep " + scenario("c172_pitch_sweep.toml") +
          " --output pitch.y --amplitude '0.5 deg' --w1 '1.9 Hz' --duration '1 min' --fit first --out " +
          (d / "b").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(d / "b" / "identify.json");
  EXPECT_NEAR(j["sweep"]["amplitude"].get<double>(), 0.5 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(j["sweep"]["w1_radps"].get<double>(), 1.9 * 2.0 * M_PI, 1e-9);
  EXPECT_NEAR(j["sweep"]["duration_s"].get<double>(), 60.0, 1e-12);
  EXPECT_GT(j["fit"]["cost"].get<double>(), 100.0);  // a first-order model of a second-order system
  EXPECT_NE(r.output.find("unacceptable by CIFER's usual rule"), std::string::npos) << r.output;
  r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --output pitch.y --amplitude '2 ft'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--amplitude"), std::string::npos) << r.output;
}

TEST(AnalysisCli, RunPlotDrawsTheStandardFigures) {
  const fs::path d = temp_dir("plot");
  const Result r = run("run " + scenario("navion_elevator_step.toml") + " --set sim.duration_s=3 --plot -q --out " +
                       d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(is_png(d / "longitudinal.png"));
  EXPECT_TRUE(is_png(d / "lateral.png"));
  EXPECT_NE(read_text(d / "longitudinal.svg").find("<svg"), std::string::npos);
}

TEST(AnalysisCli, BadInputExitsTwoWithAClearMessage) {
  Result r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --output pitch.y --dt 0.015");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("a multiple of the scenario's step 0.01 s"), std::string::npos) << r.output;
  r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --control flaps --output pitch.y");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'flaps'"), std::string::npos) << r.output;
  r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --control elevator");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("this scenario has no aircraft"), std::string::npos) << r.output;
  r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --output pitch.y --w0 5 --w1 2");
  EXPECT_EQ(r.code, 2) << r.output;
  r = run("sweep " + scenario("c172_pitch_sweep.toml") + " --output nothing.here");
  EXPECT_EQ(r.code, 2) << r.output;
  const fs::path d = temp_dir("bad");
  std::ofstream(d / "r.csv") << "time_s,a,b\n0,1,2\n0.1,1,2\n";
  r = run("identify " + (d / "r.csv").string() + " --input a --output c");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("c"), std::string::npos) << r.output;
  r = run("identify " + (d / "r.csv").string() + " --input a --output b");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("at least 16 rows"), std::string::npos) << r.output;
  r = run("modes " + scenario("navion_trim_cruise.toml") + " --class IX");
  EXPECT_EQ(r.code, 2) << r.output;
  r = run("linearize " + scenario("c172_pitch_sweep.toml") + " --speed 100");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("an [aircraft] to trim"), std::string::npos) << r.output;
}

}  // namespace
