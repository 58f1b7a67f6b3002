// `pheagle batch STUDY.toml`: one scenario flown over a grid or a Monte
// Carlo study, on every core, into one result table (docs/batch.md);
// `pheagle batch merge OUT.csv SHARD.csv...` joins the tables of shards.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <thread>

#include "app/batch_runner.h"
#include "cli/subcommands.h"
#include "sim/stop_request.h"

namespace pheagle::cli {

namespace {

struct BatchArgs {
  std::string study, out_dir, shard;
  int jobs = 0;
  bool keep_runs = false, quiet = false;
  std::string merge_out;
  std::vector<std::string> merge_in;
};

int run_study(const BatchArgs& a) {
  if (a.study.empty())
    throw InputError(SourcePlace{"pheagle batch", 0, 0}, "arguments", "a study file (pheagle batch STUDY.toml) or merge",
                     "neither");
  const BatchStudy study = load_study(a.study);
  const auto [k, n] = a.shard.empty() ? std::pair{1, 1} : parse_shard(a.shard);
  const std::filesystem::path out =
      a.out_dir.empty() ? std::filesystem::path("runs") / std::filesystem::path(a.study).stem() : std::filesystem::path(a.out_dir);
  const auto table = out / (n > 1 ? fmt::format("results-shard-{}-of-{}.csv", k, n) : std::string("results.csv"));

  BatchOptions o;
  o.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.shard_k = k;
  o.shard_n = n;
  if (a.keep_runs) o.keep_runs_dir = out / "runs";
  o.progress = !a.quiet && isatty(STDERR_FILENO);
  install_stop_handlers();
  const BatchReport r = run_batch(study, table, o, stop_flag());
  if (!a.quiet) {
    spdlog::info("{}: {} runs{}, {} already in the table, {} flown now ({} ok, {} frozen, {} crashed, {} errors) in {:.1f} s on {} threads",
                 table.string(), r.runs, n > 1 ? fmt::format(" (shard {}/{} of {})", k, n, study.runs) : "",
                 r.already_done, r.flown, r.ok, r.frozen, r.crashed, r.errors, r.wall_s, o.jobs);
    if (!r.complete) spdlog::warn("the table is not complete: run the same command again to resume");
  }
  if (r.stopped_by_signal) return 128 + r.stopped_by_signal;
  return 0;
}

int run_merge(const BatchArgs& a) {
  std::vector<std::filesystem::path> shards(a.merge_in.begin(), a.merge_in.end());
  merge_tables(a.merge_out, shards);
  if (!a.quiet) spdlog::info("merged {} tables into {}", shards.size(), a.merge_out);
  return 0;
}

}  // namespace

void add_batch_command(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<BatchArgs>();
  auto* batch = app.add_subcommand("batch", "Fly a scenario over a grid or a Monte Carlo study into one result table");
  batch->add_option("study", args->study, "Study file (TOML; see docs/batch.md)")->check(CLI::ExistingFile);
  batch->add_option("--out", args->out_dir,
                    "Output folder (default runs/<study name>): results.csv and results.json (the study), runs/ with --keep-runs");
  batch->add_option("-j,--jobs", args->jobs, "Worker threads (default: the hardware threads)")->check(CLI::Range(1, 4096));
  batch->add_option("--shard", args->shard, "K/N: fly only runs with index % N == K-1, into results-shard-K-of-N.csv");
  batch->add_flag("--keep-runs", args->keep_runs, "Also write each run's time history (runs/run_000042.csv)");
  batch->add_flag("-q,--quiet", args->quiet, "Print nothing but errors (and no progress bar)");
  auto* merge = batch->add_subcommand("merge", "Merge shard tables of one study into the table one process gives");
  merge->add_option("out", args->merge_out, "The merged table (its sidecar OUT.json is written beside it)")->required();
  merge->add_option("shards", args->merge_in, "Shard tables (results-shard-K-of-N.csv), their sidecars beside them")
      ->required()
      ->check(CLI::ExistingFile);
  batch->callback([&action, args, merge] {
    action = merge->parsed() ? std::function<int()>([args] { return run_merge(*args); })
                             : std::function<int()>([args] { return run_study(*args); });
  });
}

}  // namespace pheagle::cli
