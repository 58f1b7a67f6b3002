// Every scenario that ships in scenarios/ (all engineers' files, not only
// this area's) loads, flies its duration (up to five minutes) without freezing, and every
// signal it records stays finite. scenarios/lib/ holds subsystem files, which
// are not scenarios of their own, and fly_catalog.toml lists fly scenarios
// for the instructor panel (tests/sim/flight_catalog_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

TEST(FidelityShippedScenarios, EveryScenarioLoadsAndFliesItsDurationUpToFiveMinutes) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(PHEAGLE_SOURCE_DIR) / "scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".toml" && e.path().filename() != "fly_catalog.toml")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 13u);  // the 4 Navion flights and this area's 9 at least
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    Scenario s;
    try {
      s = load_scenario(f);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "does not load: " << e.what();
      continue;
    }
    // The fly scenarios' 3600 s only bounds a headless flight; five minutes
    // of hands-off flight is what they must survive here.
    const double t_end = std::min(s.duration_s, 300.0);
    Simulation sim(std::move(s.diagram), s.solver);
    sim.initialize();
    std::vector<SignalRef> recorded;
    for (const auto& c : s.record.columns) recorded.push_back(sim.signal_or_input(c.signal));
    bool finite = true;
    while (finite && sim.time_s() < t_end - 1e-9) {
      if (!sim.step()) break;
      for (const SignalRef& r : recorded)
        for (int i = 0; i < r.size; ++i) finite = finite && std::isfinite(r.data[i]);
    }
    EXPECT_FALSE(sim.frozen()) << "froze at t = " << sim.time_s();
    EXPECT_TRUE(finite) << "a recorded signal went non-finite by t = " << sim.time_s();
    EXPECT_GE(sim.time_s(), t_end - 1e-9);
  }
}

}  // namespace
}  // namespace pheagle
