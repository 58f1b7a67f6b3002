#pragma once
// A batch study (`pheagle batch STUDY.toml`, docs/batch.md): one scenario
// flown many times, each run with its own `--set` overrides, either every
// combination of a [grid] of values or [monte_carlo] draws from uniform and
// normal distributions, and a few statistics of chosen signals per run.
//
// A study is expanded lazily: run_inputs(study, i) gives run i's overrides
// from (study, i) alone (a Monte Carlo run draws from a stream seeded by the
// study seed and i), so any subset of runs, in any order, on any thread or
// machine, gets the same inputs as a serial run.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "sim/input_error.h"
#include "sim/random_stream.h"

namespace pheagle {

enum class StatKind { final_value, max, min, max_abs };

// One number per run: a statistic of one scalar signal over the run's steps
// (the state at t = 0 included).
struct StudyOutput {
  StatKind stat = StatKind::max;
  std::string signal;  // "block.port", "block.port[i]" or "block.input"
  std::string unit;    // the signal's unit
  std::string column;  // "max_nz_g"
  SourcePlace where;   // in the study file
};

struct Distribution {
  enum class Kind { uniform, normal };
  Kind kind = Kind::uniform;
  double a = 0, b = 0;  // uniform: low, high; normal: mean, standard deviation
};

// One varied `--set` key.
struct StudyKey {
  std::string key;     // "inputs.elevator.amplitude"
  std::string unit;    // of the values as written ("" = none)
  std::string column;  // "inputs.elevator.amplitude_deg"
  SourcePlace where;
  // Grid: the override text and the table cell of each value.
  std::vector<std::string> grid_texts, grid_cells;
  Distribution dist;  // Monte Carlo
};

struct BatchStudy {
  enum class Kind { grid, monte_carlo };
  std::filesystem::path file;
  std::filesystem::path scenario;     // resolved against the study's folder
  std::string scenario_as_written;
  std::uint64_t scenario_fnv1a = 0;   // of the scenario file's text (shards must agree)
  Kind kind = Kind::grid;
  std::vector<StudyKey> keys;         // in the order written
  std::vector<StudyOutput> outputs;   // in the order written
  std::uint64_t seed = 0;
  long runs = 0;
};

struct RunInputs {
  long index = 0;
  std::vector<ScenarioOverride> overrides;  // one per key
  std::vector<std::string> cells;           // the table cell of each key's value
  std::uint64_t sim_seed = 0;               // Simulation seed (turbulence and other streams)
};

// Parses and validates a study: every key is one the scenario takes and
// every output a scalar signal of it (both checked by loading the scenario).
// InputError with file:line for anything wrong.
BatchStudy load_study(const std::filesystem::path& file);

// Run `index`'s overrides; depends on (study, index) only.
RunInputs run_inputs(const BatchStudy& study, long index);

// One draw, in the distribution's unit.
double draw(const Distribution& d, RandomStream& stream);

// Shortest text that reads back to the same double ("-1.5", "0.1").
std::string format_number(double v);

const char* to_string(StatKind s);

}  // namespace pheagle
