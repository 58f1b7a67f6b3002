// Nested subsystems: a group of blocks in a file, used as one block.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "app/scenario.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

fs::path write_files() {
  const fs::path dir = fs::temp_directory_path() / "pheagle_subsystem_test";
  fs::create_directories(dir);
  // y = k (u - feedback): a proportional loop closed around the outer plant.
  std::ofstream(dir / "p_loop.toml") << R"(
[subsystem]
inputs = { cmd = "", meas = "" }
outputs = { y = "k.y" }
[blocks.err]
type = "sum"
signs = "+-"
inputs = { u1 = "in.cmd", u2 = "in.meas" }
[blocks.k]
type = "gain"
k = 4.0
inputs = { u = "err.y" }
)";
  std::ofstream(dir / "leaky.toml") << R"(
[subsystem]
inputs = { cmd = "" }
outputs = { y = "k.y" }
[blocks.k]
type = "gain"
k = 1.0
inputs = { u = "outside.y" }
)";
  return dir;
}

const char* kOuter = R"(
[sim]
dt_s = 0.001
[inputs]
cmd = { type = "step", at_s = 0, amplitude = 1.0 }
[blocks.plant]
type = "low_pass"
tau_s = 1.0
inputs = { u = "ctl.y" }
[blocks.ctl]
type = "subsystem"
file = "p_loop.toml"
inputs = { cmd = "cmd.y", meas = "plant.y" }
[record]
signals = ["ctl.y", "plant.y"]
)";

TEST(Subsystem, ActsAsOneBlockInTheOuterLoop) {
  const fs::path dir = write_files();
  Scenario s = load_scenario_text(kOuter, "outer.toml", dir);
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  sim.run_until(0.5);
  // Closed loop: y' = -y + K (1 - y), y(0) = 0 -> y = K/(1+K) (1 - e^{-(1+K) t}).
  const double K = 4.0, t = 0.5;
  EXPECT_NEAR(sim.signal("plant.y").data[0], K / (1 + K) * (1 - std::exp(-(1 + K) * t)), 1e-6);
  EXPECT_NEAR(sim.signal("ctl.y").data[0], K * (1 - sim.signal("plant.y").data[0]), 1e-12);
  EXPECT_NE(sim.diagram().find_block("ctl/k"), nullptr);
}

TEST(Subsystem, InnerParametersCanBeSetFromOutside) {
  const fs::path dir = write_files();
  std::string text = std::string(kOuter) + "";
  text.replace(text.find("inputs = { cmd = \"cmd.y\""), 0, "set = { \"k.k\" = 9.0 }\n");
  Scenario s = load_scenario_text(text, "outer.toml", dir);
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  sim.run_until(2.0);
  EXPECT_NEAR(sim.signal("plant.y").data[0], 9.0 / 10.0, 1e-6);
}

TEST(Subsystem, InnerBlocksCannotReachOutside) {
  const fs::path dir = write_files();
  std::string text = kOuter;
  text.replace(text.find("p_loop.toml"), 11, "leaky.toml");
  try {
    load_scenario_text(text, "outer.toml", dir);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("leaky.toml:8"), std::string::npos) << m;
    EXPECT_NE(m.find("a signal of this subsystem"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace pheagle
