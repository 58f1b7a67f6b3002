#pragma once
// CSV time histories of any signals, columns named with units
// (time_s, alt_ft, ...). Rows are formatted with std::to_chars (shortest
// text that reads back to the same double) into a preallocated buffer and
// written in large blocks, so recording every step stays cheap. The file
// is flushed and closed by close(), by the destructor, and therefore on every
// exit path of the executive: normal end, an error, Ctrl-C or SIGTERM.
//
// Durability: the buffer is also handed to the kernel every flush_period_s
// of wall-clock time (default 0.25 s), so a SIGKILL or a crash of a
// real-time flight loses at most that much. Every write and the close are
// checked (io/row_file.h): after a failure ok() is false, error() says why,
// rows() is the number of whole rows really in the file, and nothing more is
// written; the caller fails the run.
//
// Columns are resolved to where their numbers sit in every context of the
// diagram (SignalSlot offsets into Context::signals), not to one run's
// pointers: each row reads the context of the Simulation it is handed, so
// the recorder stays right when the run it observes is restored from a
// snapshot or replaced by another run of the same diagram.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/row_file.h"
#include "sim/diagram.h"
#include "sim/executive.h"

namespace pheagle {

struct RecordedSignal {
  std::string column;  // header for a scalar; vectors get column[i]
  SignalSlot signal;   // Diagram::find_signal_or_input: offset and size in Context::signals
};

class CsvRecorder : public StepObserver {
 public:
  // every_steps: write a row every N steps (1 = every step). Opens the file
  // and writes the header; throws InputError when the file cannot be made.
  // flush_period_s > 0: the longest wall-clock time a row waits in memory.
  CsvRecorder(const std::filesystem::path& file, std::vector<RecordedSignal> signals, int every_steps,
              double flush_period_s = kDefaultFlushPeriod_s);
  static constexpr double kDefaultFlushPeriod_s = 0.25;
  ~CsvRecorder() override;
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  // Appends a row if step_index is due, reading the columns from `signals`
  // (a context's Context::signals, of the diagram the columns were resolved
  // against). No allocation.
  void sample(long step_index, double t_s, std::span<const double> signals);
  // Appends a row now, due or not (a recording started mid-flight).
  void write_row(double t_s, std::span<const double> signals);
  void write_row(const Simulation& sim) { write_row(sim.time_s(), sim.context().signals); }
  void on_step(const Simulation& sim) override {
    sample(sim.step_index(), sim.time_s(), sim.context().signals);
  }
  void on_finish(const Simulation& sim) override {
    (void)sim;
    close();
  }
  void flush();
  // Idempotent; false when any write, flush or the close failed.
  bool close();
  // Rows in the file: after close (or a failure) exactly what a reader
  // finds; while recording, rows sampled so far.
  long rows() const;
  bool ok() const;
  const std::string& error() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  void write_header();
  void flush_if_due();
  std::filesystem::path path_;
  std::vector<RecordedSignal> signals_;
  size_t signals_needed_ = 0;  // the end of the last column in Context::signals
  int every_;
  std::int64_t flush_period_ns_;
  std::int64_t last_flush_ns_ = 0;
  std::unique_ptr<RowFile> file_;
  bool closed_ = false;
  std::vector<char> buffer_;
  size_t used_ = 0;
  long buffered_rows_ = 0;
  long rows_ = 0;
};

}  // namespace pheagle
