// The instructor's recorder: each start opens the next file of the series
// (run.csv, run_2.csv, ...), writes the instant of the start as its first
// row whatever the row rate's phase, and each stop flushes and closes; a
// later flight keeps files already on disk. Read back from the files.
#include "io/switchable_recorder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/scenario.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Rig {
  Rig() {
    dir = fs::temp_directory_path() / ("pheagle_switchable_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    Scenario sc = load_scenario_text(
        "[sim]\ndt_s = 0.01\n[blocks.c]\ntype = \"constant\"\nvalue = 2.5\nunit = \"ft\"\n", "r.toml", dir);
    sim = std::make_unique<Simulation>(std::move(sc.diagram), sc.solver);
    sim->initialize();
  }
  ~Rig() { fs::remove_all(dir); }
  std::vector<RecordedSignal> cols() const { return {{"c_ft", sim->diagram().find_signal("c.y")}}; }
  void steps(int n) {
    for (int i = 0; i < n; ++i) {
      sim->step();
      rec->on_step(*sim);
    }
  }
  fs::path dir;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<SwitchableRecorder> rec;
};

TEST(SwitchableRecorder, EachStartOpensTheNextFileAndTheStartInstantIsItsFirstRow) {
  Rig r;
  r.rec = std::make_unique<SwitchableRecorder>(r.dir / "run.csv", r.cols(), 5);  // a row every 5 steps
  r.steps(3);  // not recording: nothing written
  EXPECT_FALSE(fs::exists(r.dir / "run.csv"));
  r.rec->start_recording(*r.sim);  // at t = 0.03, off the 5-step phase
  EXPECT_TRUE(r.rec->recording());
  r.steps(12);  // rows at steps 5, 10, 15
  r.rec->stop_recording();
  EXPECT_FALSE(r.rec->recording());
  auto l = lines_of(r.dir / "run.csv");
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[0], "time_s,c_ft");
  EXPECT_EQ(l[1], "0.03,2.5");
  EXPECT_EQ(l[2], "0.05,2.5");
  EXPECT_EQ(l[4], "0.15,2.5");
  EXPECT_EQ(r.rec->rows(), 4);
  r.steps(10);  // stopped: the file does not grow
  EXPECT_EQ(lines_of(r.dir / "run.csv").size(), 5u);
  r.rec->start_recording(*r.sim);
  r.steps(5);
  r.rec->on_finish(*r.sim);  // the flight's end closes it
  ASSERT_EQ(r.rec->files_written(), 2);
  EXPECT_EQ(r.rec->path_of(1), r.dir / "run_2.csv");
  l = lines_of(r.dir / "run_2.csv");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "0.25,2.5");
  EXPECT_EQ(l[2], "0.3,2.5");
}

TEST(SwitchableRecorder, ALaterFlightKeepsFilesAlreadyWritten) {
  Rig r;
  fs::create_directories(r.dir);
  std::ofstream(r.dir / "run.csv") << "earlier flight\n";
  std::ofstream(r.dir / "run_2.csv") << "earlier flight\n";
  r.rec = std::make_unique<SwitchableRecorder>(r.dir / "run.csv", r.cols(), 1, true);
  r.rec->start_recording(*r.sim);
  r.rec->stop_recording();
  EXPECT_EQ(r.rec->path_of(0), r.dir / "run_3.csv");
  EXPECT_EQ(lines_of(r.dir / "run.csv")[0], "earlier flight");
  EXPECT_EQ(lines_of(r.dir / "run_2.csv")[0], "earlier flight");
  // Without keep_existing the series starts over, as `pheagle run` does.
  SwitchableRecorder fresh(r.dir / "run.csv", r.cols(), 1);
  fresh.start_recording(*r.sim);
  fresh.stop_recording();
  EXPECT_EQ(lines_of(r.dir / "run.csv")[0], "time_s,c_ft");
}

TEST(SwitchableRecorder, RowsComeFromTheRunItIsHanded) {
  // Columns are places in every context of the diagram, not one run's
  // pointers: a second run of the same diagram, tuned differently, records
  // its own values.
  Rig r;
  Simulation other(r.sim->shared_diagram(), r.sim->solver_kind());
  other.initialize();
  const double v = 7.25;
  other.set_param("c", "value", std::span<const double>(&v, 1));
  other.reevaluate();
  r.rec = std::make_unique<SwitchableRecorder>(r.dir / "run.csv", r.cols(), 1);
  r.rec->start_recording(*r.sim);
  r.rec->on_step(other);
  r.rec->stop_recording();
  const auto l = lines_of(r.dir / "run.csv");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "0,2.5");
  EXPECT_EQ(l[2], "0,7.25");
}

}  // namespace
}  // namespace pheagle
