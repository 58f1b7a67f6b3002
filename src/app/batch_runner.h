#pragma once
// Runs a batch study (app/batch_study.h) on N threads into its result table
// (app/batch_table.h). Each run loads and builds its own scenario with its
// overrides and flies it in its own Simulation, seeded from the study seed
// and its run index, so a run gives the same bits on any thread, in any
// order, in any shard. Rows are appended and flushed as runs finish; runs
// already in the table (a killed study) are not flown again.
#include <atomic>
#include <filesystem>
#include <string>

#include "app/batch_study.h"
#include "app/batch_table.h"

namespace pheagle {

struct BatchOptions {
  int jobs = 1;                          // worker threads
  int shard_k = 1, shard_n = 1;          // runs with index % shard_n == shard_k - 1
  std::filesystem::path keep_runs_dir;   // each run's CSV here (run_000042.csv); empty = none
  bool progress = false;                 // a progress bar on stderr
};

struct BatchReport {
  long runs = 0;          // of this shard
  long already_done = 0;  // found in the table at start
  long flown = 0;         // this time
  long ok = 0, frozen = 0, crashed = 0, errors = 0;  // of the whole table
  bool complete = false;  // every run of the shard is in the table (it is then sorted)
  int stopped_by_signal = 0;
  double wall_s = 0;
};

// One run: load (with the run's overrides), fly for the scenario's duration,
// reduce the outputs. Never throws for bad input: the run's status says it.
RunResult fly_run(const BatchStudy& study, const RunInputs& in, const std::filesystem::path& keep_csv,
                  const std::atomic<int>& stop);

// The table is `table` (its sidecar beside it). InputError when the table
// or its sidecar belongs to another study.
BatchReport run_batch(const BatchStudy& study, const std::filesystem::path& table, const BatchOptions& options,
                      const std::atomic<int>& stop);

// "K/N" -> (K, N), 1 <= K <= N; InputError otherwise.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace pheagle
