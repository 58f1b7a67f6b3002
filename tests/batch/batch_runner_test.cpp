// Running studies: outputs against the closed form of a lag, the same bytes
// serially and on threads, statuses, resume after a kill, shards and merge.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "app/batch_runner.h"
#include "batch/batch_fixture.h"

namespace pheagle {
namespace {

using testing::batch_dir;
using testing::file_text;
using testing::write_file;

const std::atomic<int> kNoStop{0};

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) cells.push_back(std::exchange(cell, {}));
    else cell += c;
  }
  cells.push_back(cell);
  return cells;
}

std::vector<std::vector<std::string>> table_cells(const std::filesystem::path& p) {
  std::istringstream in(file_text(p));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(split_cells(line));
  return rows;
}

struct StudyFiles {
  std::filesystem::path dir, study;
};

StudyFiles make_study(const std::string& name, const std::string& text) {
  const auto d = batch_dir(name);
  write_file(d / "lag.toml", testing::kLagScenario);
  return {d, write_file(d / "study.toml", text)};
}

BatchReport run(const StudyFiles& f, const std::filesystem::path& table, int jobs, int k = 1, int n = 1) {
  BatchOptions o;
  o.jobs = jobs;
  o.shard_k = k;
  o.shard_n = n;
  return run_batch(load_study(f.study), table, o, kNoStop);
}

constexpr const char* kMonteCarlo = R"(scenario = "lag.toml"
[monte_carlo]
runs = 24
seed = 11
"inputs.u.amplitude" = { distribution = "normal", mean = 1, sd = 0.5 }
"blocks.lag.tau_s" = { distribution = "uniform", low = "200 ms", high = "1 s" }
[outputs]
final = ["lag.y"]
max_abs = ["lag.y"]
)";

TEST(BatchRunner, OutputsMatchTheLagsClosedForm) {
  const auto f = make_study("closed_form", R"(scenario = "lag.toml"
[grid]
"inputs.u.amplitude" = [2, -3]
"blocks.lag.tau_s" = ["0.5 s", "1000 ms"]
[outputs]
final = ["lag.y", "u.y"]
max = ["lag.y"]
min = ["lag.y"]
max_abs = ["lag.y"]
)");
  const auto table = f.dir / "out" / "results.csv";
  const BatchReport r = run(f, table, 2);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.flown, 4);
  EXPECT_EQ(r.ok, 4);
  const auto rows = table_cells(table);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"run", "inputs.u.amplitude", "blocks.lag.tau_s", "final_lag.y",
                                               "final_u.y", "max_lag.y", "min_lag.y", "max_abs_lag.y", "status", "message"}));
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& c = rows[i];
    ASSERT_EQ(c.size(), 10u);
    EXPECT_EQ(c[0], std::to_string(i - 1));
    const double a = std::stod(c[1]), tau = std::stod(c[2]);
    EXPECT_EQ(a, i <= 2 ? 2.0 : -3.0);
    EXPECT_EQ(tau, i % 2 ? 0.5 : 1.0);
    // y(5) = A (1 - exp(-4 / tau)); the step's onset is resolved to within a
    // step (RK4's last stage of the step before sees it), which bounds the error.
    const double y5 = a * (1 - std::exp(-4 / tau));
    const double bound = std::abs(a) * (0.01 / tau) * std::exp(-4 / tau) + 1e-8;
    EXPECT_NEAR(std::stod(c[3]), y5, bound) << "run " << c[0];
    EXPECT_EQ(std::stod(c[4]), a);  // the step itself
    EXPECT_NEAR(std::stod(c[5]), std::max(a > 0 ? y5 : 0.0, 0.0), bound);   // monotone: max at the end or 0 at t = 0
    EXPECT_NEAR(std::stod(c[6]), std::min(a < 0 ? y5 : 0.0, 0.0), bound);
    EXPECT_NEAR(std::stod(c[7]), std::abs(y5), bound);
    EXPECT_EQ(c[8], "ok");
    EXPECT_EQ(c[9], "");
  }
}

TEST(BatchRunner, ThreadsGiveTheSerialTableByteForByte) {
  const auto f = make_study("threads", kMonteCarlo);
  run(f, f.dir / "serial" / "results.csv", 1);
  run(f, f.dir / "threads" / "results.csv", 3);
  const std::string serial = file_text(f.dir / "serial" / "results.csv");
  EXPECT_EQ(serial, file_text(f.dir / "threads" / "results.csv"));
  EXPECT_EQ(file_text(f.dir / "serial" / "results.json"), file_text(f.dir / "threads" / "results.json"));
  // Not trivially equal: 24 different runs, in order.
  const auto rows = table_cells(f.dir / "serial" / "results.csv");
  ASSERT_EQ(rows.size(), 25u);
  std::set<std::string> finals;
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], std::to_string(i - 1));
    finals.insert(rows[i][3]);
  }
  EXPECT_EQ(finals.size(), 24u);
}

TEST(BatchRunner, StatusesSayWhichRunsFrozeOrFailedToLoad) {
  const auto f = make_study("statuses", R"(scenario = "lag.toml"
[grid]
"blocks.lag.k" = [1, 1e308]
"sim.dt_s" = [0.01, 5]
[outputs]
max_abs = ["lag.y"]
)");
  const auto table = f.dir / "results.csv";
  const BatchReport r = run(f, table, 2);
  EXPECT_EQ(r.ok, 1);
  EXPECT_EQ(r.frozen, 1);
  EXPECT_EQ(r.errors, 2);
  const auto rows = table_cells(table);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1][4], "ok");
  EXPECT_EQ(rows[2][4], "error");  // dt 5 s: the scenario rejects it at load
  EXPECT_EQ(rows[2][3], "");
  EXPECT_NE(rows[2][5].find("dt_s"), std::string::npos) << rows[2][5];
  // k u = 2e308 overflows when the step arrives at t = 1 s: the run froze
  // with the outputs of its last good state (before the step, y = 0).
  EXPECT_EQ(rows[3][4], "frozen");
  EXPECT_EQ(rows[3][3], "0");
  EXPECT_EQ(rows[3][5], "froze at t = 0.99 s: a non-finite derivative");
  EXPECT_EQ(rows[4][4], "error");
}

TEST(BatchRunner, ResumeFliesOnlyTheRunsNotInTheTable) {
  const auto f = make_study("resume", kMonteCarlo);
  const auto full = f.dir / "full" / "results.csv";
  run(f, full, 2);
  const std::string complete = file_text(full);

  // A killed study: some rows in finishing order, one with a value changed
  // (so a run flown again would show), and a torn last line.
  const auto rows = table_cells(full);
  std::istringstream in(complete);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const auto part = f.dir / "part" / "results.csv";
  std::filesystem::create_directories(part.parent_path());
  std::filesystem::copy_file(f.dir / "full" / "results.json", f.dir / "part" / "results.json");
  std::string tampered = lines[1 + 5];
  tampered.replace(tampered.find(rows[1 + 5][3]), rows[1 + 5][3].size(), "12345");
  write_file(part, lines[0] + "\n" + lines[1 + 9] + "\n" + tampered + "\n" + lines[1 + 0] + "\n" + lines[1 + 3].substr(0, 9));

  const BatchReport r = run(f, part, 2);
  EXPECT_EQ(r.already_done, 3);
  EXPECT_EQ(r.flown, 21);
  EXPECT_TRUE(r.complete);
  std::string expected = complete;
  expected.replace(expected.find(lines[1 + 5]), lines[1 + 5].size(), tampered);
  EXPECT_EQ(file_text(part), expected);  // sorted, run 3 flown again, run 5 kept as found

  // Resuming a complete table flies nothing and changes nothing.
  const BatchReport again = run(f, part, 2);
  EXPECT_EQ(again.flown, 0);
  EXPECT_EQ(file_text(part), expected);
}

TEST(BatchRunner, ATableOfAnotherStudyIsNotResumed) {
  const auto f = make_study("other_study", kMonteCarlo);
  const auto table = f.dir / "results.csv";
  run(f, table, 1);
  std::string other = kMonteCarlo;
  other.replace(other.find("seed = 11"), 9, "seed = 12");
  write_file(f.study, other);
  try {
    run(f, table, 1);
    FAIL() << "resumed another study's table";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another study"), std::string::npos) << e.what();
  }
}

TEST(BatchRunner, MergedShardsAreTheSingleProcessTable) {
  const auto f = make_study("shards", kMonteCarlo);
  run(f, f.dir / "single" / "results.csv", 2);
  std::vector<std::filesystem::path> shards;
  for (int k = 3; k >= 1; --k) {
    shards.push_back(f.dir / "shards" / ("results-shard-" + std::to_string(k) + "-of-3.csv"));
    const BatchReport r = run(f, shards.back(), 1, k, 3);
    EXPECT_EQ(r.runs, 8);
    EXPECT_TRUE(r.complete);
    for (const auto& row : table_cells(shards.back()))
      if (row[0] != "run") {
        EXPECT_EQ(std::stol(row[0]) % 3, k - 1);
      }
  }
  merge_tables(f.dir / "merged.csv", shards);
  EXPECT_EQ(file_text(f.dir / "merged.csv"), file_text(f.dir / "single" / "results.csv"));
  EXPECT_EQ(file_text(f.dir / "merged.json"), file_text(f.dir / "single" / "results.json"));

  // Missing a shard, or a shard twice: an error, not a partial table.
  auto merge_error = [&](const std::vector<std::filesystem::path>& in) {
    try {
      merge_tables(f.dir / "bad.csv", in);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(merge_error({shards[0], shards[1]}).find("no shard 1/3"), std::string::npos);
  EXPECT_NE(merge_error({shards[0], shards[0], shards[1], shards[2]}).find("again"), std::string::npos);
  // A shard of another study (another seed).
  const auto g = make_study("shards_other", std::string(kMonteCarlo).replace(std::string(kMonteCarlo).find("seed = 11"), 9, "seed = 5"));
  const auto foreign = g.dir / "results-shard-3-of-3.csv";
  run(g, foreign, 1, 3, 3);
  EXPECT_NE(merge_error({foreign, shards[1], shards[2]}).find("'seed' differs"), std::string::npos)
      << merge_error({foreign, shards[1], shards[2]});
  // An incomplete shard (a killed one): its row count is checked.
  const auto short_shard = f.dir / "short" / "results-shard-1-of-3.csv";
  std::filesystem::create_directories(short_shard.parent_path());
  std::filesystem::copy_file(shards[2], short_shard);  // shard 1/3, less its last row
  std::filesystem::copy_file(sidecar_path(shards[2]), sidecar_path(short_shard));
  const std::string text = file_text(short_shard);
  write_file(short_shard, text.substr(0, text.rfind('\n', text.size() - 2) + 1));
  EXPECT_NE(merge_error({shards[0], shards[1], short_shard}).find("resume it"), std::string::npos);
}

TEST(BatchRunner, KeepRunsWritesEachRunsTimeHistory) {
  const auto f = make_study("keep_runs", R"(scenario = "lag.toml"
[grid]
"inputs.u.amplitude" = [2, -3]
[outputs]
final = ["lag.y"]
)");
  BatchOptions o;
  o.jobs = 2;
  o.keep_runs_dir = f.dir / "runs";
  run_batch(load_study(f.study), f.dir / "results.csv", o, kNoStop);
  const auto table = table_cells(f.dir / "results.csv");
  for (int i = 0; i < 2; ++i) {
    const auto run_csv = table_cells(f.dir / "runs" / ("run_00000" + std::to_string(i) + ".csv"));
    ASSERT_EQ(run_csv.size(), 502u);  // header, t = 0 .. 5 s every 0.01 s
    EXPECT_EQ(run_csv[0], (std::vector<std::string>{"time_s", "u.y", "lag.y"}));
    EXPECT_EQ(run_csv.back()[2], table[static_cast<size_t>(i + 1)][2]);  // the final value in the table
  }
}

TEST(BatchRunner, ShardTextIsChecked) {
  EXPECT_EQ(parse_shard("2/4"), (std::pair{2, 4}));
  for (const char* bad : {"0/4", "5/4", "2", "2/", "a/4", "2/4x", "-1/4"}) EXPECT_THROW(parse_shard(bad), InputError) << bad;
}

}  // namespace
}  // namespace pheagle

namespace pheagle {
namespace {

// A run whose vehicle goes below the ground (issue 15): the row says
// "crashed" with when and where; a grid value that keeps it in the air is
// "ok". The aileron step from the SAD's 2.153 ft meets the ground at 4.49 s
// (tests/sim/below_ground_test.cpp finds that step from the free flight).
TEST(BatchRunner, ARunBelowTheGroundIsRecordedAsCrashed) {
  const auto d = batch_dir("below_ground");
  write_file(d / "spiral.toml", "[sim]\nduration_s = 10\n[aircraft]\nsad = \"navion.sad\"\n"
                                "[inputs]\naileron = { type = \"step\", at_s = 1, amplitude = \"2 deg\" }\n");
  const auto study = write_file(d / "study.toml", R"(scenario = "spiral.toml"
[grid]
"initial.alt_ft" = [2.153, 4000]
[outputs]
min = ["aircraft.alt_ft"]
)");
  const BatchReport r = run_batch(load_study(study), d / "results.csv", BatchOptions{}, kNoStop);
  EXPECT_EQ(r.crashed, 1);
  EXPECT_EQ(r.ok, 1);
  const auto rows = table_cells(d / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  const auto& header = rows[0];
  const size_t status = static_cast<size_t>(std::find(header.begin(), header.end(), "status") - header.begin());
  ASSERT_LT(status + 1, header.size());
  EXPECT_EQ(rows[1][status], "crashed");
  EXPECT_EQ(rows[1][status + 1].rfind("below ground at t = 4.490 s", 0), 0u) << rows[1][status + 1];
  EXPECT_EQ(rows[2][status], "ok");
  EXPECT_LT(std::stod(rows[1][2]), 0.0);  // the minimum altitude: the step below the ground
  EXPECT_GT(std::stod(rows[2][2]), 3000.0);
}

}  // namespace
}  // namespace pheagle
