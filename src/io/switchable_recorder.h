#pragma once
// The fly loop's recorder: a CsvRecorder the instructor starts and stops
// (sim/recording_control.h). Each start opens the next file of a series in
// the flight's folder, run.csv, run_2.csv, run_3.csv, ..., so no recording
// overwrites another of the same flight; each stop flushes and closes. While
// stopped, on_step does nothing; while recording it forwards to the open
// CsvRecorder (no allocation). The flight's end closes it like any observer.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/csv_recorder.h"
#include "sim/recording_control.h"

namespace pheagle {

class SwitchableRecorder final : public StepObserver, public RecordingControl {
 public:
  // `first_file` (e.g. runs/fly_navion/run.csv) names the series: its stem
  // and extension give run_2.csv and on. Nothing is opened until started.
  // `keep_existing`: skip names already on disk (a later flight of the same
  // program keeps what earlier ones wrote); otherwise the series starts
  // over at first_file, as `pheagle run` replaces its run.csv.
  SwitchableRecorder(std::filesystem::path first_file, std::vector<RecordedSignal> signals, int every_steps,
                     bool keep_existing = false, double flush_period_s = CsvRecorder::kDefaultFlushPeriod_s);

  void on_step(const Simulation& sim) override;
  void on_finish(const Simulation& sim) override;

  void start_recording(const Simulation& sim) override;
  void stop_recording() override;
  bool recording() const override { return current_ != nullptr; }
  long rows() const override { return rows_; }
  std::string_view file() const override { return file_; }
  // The first I/O error of any file of the series ("" = none): the flight
  // fails with it (a recording that lost rows is not a recording).
  const std::string& error() const { return error_; }
  int files_written() const { return static_cast<int>(written_.size()); }
  const std::filesystem::path& path_of(int k) const { return written_[static_cast<std::size_t>(k)]; }

 private:
  std::filesystem::path series_name(int n) const;  // n = 1: first_file; n >= 2: stem_n.ext

  std::filesystem::path first_;
  std::vector<RecordedSignal> signals_;
  int every_;
  bool keep_existing_;
  double flush_period_s_;
  std::string error_;
  std::unique_ptr<CsvRecorder> current_;
  long rows_ = 0;
  int next_n_ = 1;
  std::vector<std::filesystem::path> written_;
  std::string file_;
};

}  // namespace pheagle
