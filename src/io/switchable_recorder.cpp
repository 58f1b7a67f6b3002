#include "io/switchable_recorder.h"

#include "sim/simulation.h"

namespace pheagle {

SwitchableRecorder::SwitchableRecorder(std::filesystem::path first_file, std::vector<RecordedSignal> signals,
                                       int every_steps, bool keep_existing, double flush_period_s)
    : first_(std::move(first_file)),
      signals_(std::move(signals)),
      every_(every_steps),
      keep_existing_(keep_existing),
      flush_period_s_(flush_period_s) {}

std::filesystem::path SwitchableRecorder::series_name(int n) const {
  if (n == 1) return first_;
  std::filesystem::path p = first_;
  p.replace_filename(first_.stem().string() + "_" + std::to_string(n) + first_.extension().string());
  return p;
}

void SwitchableRecorder::start_recording(const Simulation& sim) {
  if (current_) return;
  std::filesystem::path p = series_name(next_n_++);
  while (keep_existing_ && std::filesystem::exists(p)) p = series_name(next_n_++);
  current_ = std::make_unique<CsvRecorder>(p, signals_, every_, flush_period_s_);
  written_.push_back(p);
  file_ = p.string();
  // The instant the instructor pressed record is the first row, whatever
  // the row rate's phase.
  current_->write_row(sim);
  rows_ = current_->rows();
}

void SwitchableRecorder::stop_recording() {
  if (!current_) return;
  if (!current_->close() && error_.empty()) error_ = current_->error();
  rows_ = current_->rows();
  current_.reset();
}

void SwitchableRecorder::on_step(const Simulation& sim) {
  if (!current_) return;
  current_->on_step(sim);
  rows_ = current_->rows();
}

void SwitchableRecorder::on_finish(const Simulation& sim) {
  (void)sim;
  stop_recording();
}

}  // namespace pheagle
