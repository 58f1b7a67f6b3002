#pragma once
// A time history from one column of a CSV file, for replaying recorded or
// hand-made control inputs.
//
// File format: comma-separated, a header row of column names first; blank
// lines and lines starting with '#' are skipped; names may be quoted. Names
// carry units (time_s, elevator_rad, q_degps): a known unit suffix after the
// last '_' converts the column to the unit asked for. Only the two columns
// used must be numeric; every row must have as many cells as the header.
// Times must not decrease; a repeated time is a jump (the later row holds
// from that time on).
//
// Playback (SeriesCursor), with t_0 .. t_n-1 the times and y_i the values:
//   linear: y = y_i + (y_i+1 - y_i) (t - t_i) / (t_i+1 - t_i),  t_i <= t < t_i+1
//   hold:   y = y_i                                             t_i <= t < t_i+1
//   before t_0: y_0 (hold) or 0 (zero); after t_n-1: y_n-1 (hold) or 0 (zero)
// The cursor remembers the last interval and walks from it, so stepping
// forward costs O(1) per call, going back in time (a reset) still works, and
// no call allocates.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pheagle {

struct CsvSeries {
  std::vector<double> t_s;  // non-decreasing, in seconds
  std::vector<double> y;    // in the unit asked for
  std::string file;         // for messages
};

// The unit a column name carries ("elevator_deg" -> "deg", "q_degps" ->
// "deg/s"); nullopt when the part after the last '_' is not a known unit.
std::optional<std::string> unit_of_column(const std::string& column);

// Loads `column` against `time_column`, converted to `unit` ("" = as written)
// when the column name has a known unit suffix. Throws InputError naming the
// file, line and column of the first bad cell, or of the header when a
// column is missing.
CsvSeries load_csv_series(const std::filesystem::path& file, const std::string& time_column,
                          const std::string& column, const std::string& unit);

// The same from the text of a file; origin names it in messages.
CsvSeries parse_csv_series(const std::string& csv_text, const std::string& origin, const std::string& time_column,
                           const std::string& column, const std::string& unit);

enum class Interpolation { linear, hold };
enum class Outside { hold, zero };

// The series at time t_s, searching from the interval index `i` (the last
// call's; 0 for a fresh start) and leaving it at the interval used: a
// sequence of nearby times costs a step or two each. The one look-up of a
// recorded series (SeriesCursor, the csv_replay block's per-run cursor).
double sample_series(const std::vector<double>& t, const std::vector<double>& y, double t_s,
                     Interpolation interpolation, Outside before, Outside after, size_t& i);

class SeriesCursor {
 public:
  SeriesCursor(const CsvSeries& series, Interpolation interpolation, Outside before,
               Outside after);
  double at(double t_s);

 private:
  const std::vector<double>& t_;
  const std::vector<double>& y_;
  Interpolation interpolation_;
  Outside before_, after_;
  size_t i_ = 0;  // the interval [t_i, t_i+1) of the last call
};

}  // namespace pheagle
