#pragma once
// The result table of a batch study: CSV, one row a run (run index, the
// run's input values, its outputs, status, message), and a JSON sidecar
// beside it (same name, .json) that describes the study, so shards made on
// different machines can be checked to be of one study before they merge.
//
// The table is append-only while a study runs (one flushed row per finished
// run, in the order runs finish), which is what lets a killed study resume:
// the rows already there are read back and their runs are not flown again;
// a torn last line (no newline) is dropped. When every run of the table is
// in, it is rewritten sorted by run index, so a study gives the same bytes
// however it ran: serially, on N threads, or as merged shards.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/batch_study.h"

namespace pheagle {

struct RunResult {
  // crashed: a crash flag stopped the run (a gear crash, below the ground;
  // sim/crash_watch.h); its values are those up to that step.
  enum class Status { ok, frozen, crashed, error, stopped };
  long index = 0;
  Status status = Status::ok;
  std::vector<double> values;  // one per study output (empty for an error)
  std::string message;         // why a run froze, crashed or failed
};

const char* to_string(RunResult::Status s);

// "run,<key columns>,<output columns>,status,message"
std::string table_header(const BatchStudy& study);
// One row (no newline). Numbers in shortest round-trip form; a run that
// failed to load has empty output cells.
std::string format_row(const BatchStudy& study, const RunInputs& in, const RunResult& r);

// The rows of a table, by run index. The header must be `header` (else
// InputError: the table belongs to another study). A last line without a
// newline is a torn write: dropped, and with `repair` cut from the file.
std::map<long, std::string> read_table_rows(const std::filesystem::path& table, const std::string& header,
                                            bool repair);
// Header and rows sorted by run index, written whole (temp file + rename).
void write_table(const std::filesystem::path& table, const std::string& header,
                 const std::map<long, std::string>& rows);

// results.csv -> results.json
std::filesystem::path sidecar_path(const std::filesystem::path& table);
// What the study is (deterministic: no times, no host names); "shard" only
// when shard_n > 1.
nlohmann::json study_description(const BatchStudy& study, int shard_k, int shard_n);
// Writes the sidecar, or checks that an existing one describes the same study
// (resuming into a folder of another study is an error, not a mixed table).
void write_or_check_sidecar(const std::filesystem::path& table, const nlohmann::json& description);

// Merges complete shard tables of one study into the table (and sidecar)
// a single process gives. InputError when the shards are of different
// studies, overlap, miss a shard, or miss runs.
void merge_tables(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards);

}  // namespace pheagle
