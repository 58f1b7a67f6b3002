#include "sources/recorded_flight.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "sim/input_error.h"
#include "sources/csv_series.h"

namespace pheagle {

namespace {

struct Column {
  const char* name;
  const char* unit;
  bool required;
  double fallback;  // when the file lacks the column
};

// Indices into kColumns, used below by name.
enum : int { kNorth, kEast, kAlt, kPhi, kTheta, kPsi, kU, kV, kW, kVn, kVe, kVd };
constexpr Column kColumns[] = {
    {"north_ft", "ft", true, 0},      {"east_ft", "ft", true, 0},        {"alt_ft", "ft", true, 0},
    {"phi_rad", "rad", true, 0},      {"theta_rad", "rad", true, 0},     {"psi_rad", "rad", true, 0},
    {"u_fps", "ft/s", false, 0},      {"v_fps", "ft/s", false, 0},       {"w_fps", "ft/s", false, 0},
    {"vnorth_fps", "ft/s", false, 0}, {"veast_fps", "ft/s", false, 0},   {"vdown_fps", "ft/s", false, 0},
    {"p_radps", "rad/s", false, 0},   {"q_radps", "rad/s", false, 0},    {"r_radps", "rad/s", false, 0},
    {"vt_fps", "ft/s", false, 0},     {"alpha_rad", "rad", false, 0},    {"beta_rad", "rad", false, 0},
    {"qbar_psf", "psf", false, 0},    {"nz_g", "g", false, 1},           {"ny_g", "g", false, 0},
    {"elevator_rad", "rad", false, 0}, {"aileron_rad", "rad", false, 0}, {"rudder_rad", "rad", false, 0},
    {"throttle", "1", false, 0},
};
constexpr int kNumColumns = static_cast<int>(std::size(kColumns));

std::vector<std::string> header_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') break;
  std::vector<std::string> names;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
    names.push_back(cell);
  }
  return names;
}

class RecordedFlight final : public Block {
 public:
  RecordedFlight(const std::string& name, const std::filesystem::path& file, const std::string& time_column,
                 double start_s, const SourcePlace& where)
      : Block("recorded_flight", name) {
    const std::vector<std::string> header = header_of(file);
    auto has = [&](const char* c) { return std::find(header.begin(), header.end(), c) != header.end(); };
    for (int k = 0; k < kNumColumns; ++k) {
      const Column& col = kColumns[k];
      out_[k] = declare_output(col.name, 1, col.unit, false, col.required ? "from the file" : "from the file when it has the column");
      if (has(col.name)) {
        series_[k] = load_csv_series(file, time_column, col.name, col.unit);
        present_[k] = true;
      } else if (col.required) {
        throw InputError(where, "recorded flight " + file.string(), std::string("a column ") + col.name,
                         "none in its header");
      }
    }
    unwrap(series_[kPsi].y);
    quat_ = declare_output("quat", 4, "1", false, "body-from-NED quaternion from phi, theta, psi (3-2-1)");
    start_ = declare_param("start_s", start_s, "s", true, "time at which the file's time 0 plays");
    cursor_ = declare_cache(kNumColumns);
  }

  void calc_state_outputs(const BlockContext& c) const override {
    const double tau = c.t_s() - c.param(start_);
    double* cursor = c.cache(cursor_);
    double v[kNumColumns];
    for (int k = 0; k < kNumColumns; ++k) {
      if (!present_[k]) {
        v[k] = kColumns[k].fallback;
        continue;
      }
      auto i = static_cast<std::size_t>(cursor[k]);
      v[k] = sample_series(series_[k].t_s, series_[k].y, tau, Interpolation::linear, Outside::hold, Outside::hold, i);
      cursor[k] = static_cast<double>(i);
    }
    v[kPsi] = std::remainder(v[kPsi], 2 * M_PI);
    const double cf = std::cos(v[kPhi] / 2), sf = std::sin(v[kPhi] / 2), ct = std::cos(v[kTheta] / 2),
                 st = std::sin(v[kTheta] / 2), cp = std::cos(v[kPsi] / 2), sp = std::sin(v[kPsi] / 2);
    double* q = c.out(quat_);
    q[0] = cf * ct * cp + sf * st * sp;
    q[1] = sf * ct * cp - cf * st * sp;
    q[2] = cf * st * cp + sf * ct * sp;
    q[3] = cf * ct * sp - sf * st * cp;
    if (!present_[kVn]) ned_velocity(v);
    for (int k = 0; k < kNumColumns; ++k) c.out(out_[k])[0] = v[k];
  }

 private:
  // Adds whole turns where a heading jumps by more than half a turn between
  // rows; rows between jumps keep their recorded values bit for bit.
  static void unwrap(std::vector<double>& a) {
    double turns = 0, previous = a.empty() ? 0 : a[0];
    for (std::size_t i = 1; i < a.size(); ++i) {
      const double recorded = a[i];
      if (recorded - previous > M_PI) turns -= 1;
      if (recorded - previous < -M_PI) turns += 1;
      previous = recorded;
      if (turns != 0) a[i] = recorded + 2 * M_PI * turns;
    }
  }
  // v_NED = C_bN^T v_body, C_bN the 3-2-1 body-from-NED rotation.
  static void ned_velocity(double* v) {
    const double cf = std::cos(v[kPhi]), sf = std::sin(v[kPhi]), ct = std::cos(v[kTheta]), st = std::sin(v[kTheta]),
                 cp = std::cos(v[kPsi]), sp = std::sin(v[kPsi]);
    const double u = v[kU], vv = v[kV], w = v[kW];
    v[kVn] = ct * cp * u + (sf * st * cp - cf * sp) * vv + (cf * st * cp + sf * sp) * w;
    v[kVe] = ct * sp * u + (sf * st * sp + cf * cp) * vv + (cf * st * sp - sf * cp) * w;
    v[kVd] = -st * u + sf * ct * vv + cf * ct * w;
  }

  std::array<OutputPort, kNumColumns> out_;
  std::array<CsvSeries, kNumColumns> series_;
  std::array<bool, kNumColumns> present_{};
  OutputPort quat_;
  Param start_;
  CacheSlot cursor_;
};

std::filesystem::path resolve(const std::string& file, const std::filesystem::path& dir) {
  std::filesystem::path p(file);
  return p.is_relative() && !dir.empty() ? dir / p : p;
}

constexpr const char* kEquations = R"(tau = t - start_s; each column y(tau) linear between rows, held outside the file
  quat = 3-2-1 Euler (phi, theta, psi) -> q0..q3, scalar first (psi unwrapped at load)
  without vnorth/veast/vdown columns: v_NED = C_bN(phi, theta, psi)^T (u, v, w)
Columns: north_ft east_ft alt_ft phi_rad theta_rad psi_rad (required); u v w_fps, p q r_radps,
vt_fps alpha_rad beta_rad qbar_psf nz_g ny_g, the controls (optional): the names `pheagle run` records.
Source: thesis, "Network" (recorded and flight-test data played slower or faster than real time).)";

}  // namespace

double recorded_flight_duration_s(const std::string& csv_file, const std::string& time_column) {
  const CsvSeries s = load_csv_series(csv_file, time_column, time_column, "s");
  return s.t_s.empty() ? 0 : s.t_s.back();
}

double recorded_flight_step_s(const std::string& csv_file, const std::string& time_column) {
  // The mean step, not the smallest difference: rows written at k * dt read
  // back as k * dt, and (t_last - t_0) / (n - 1) is dt itself, where a
  // difference of two rows is dt plus a rounding error.
  const CsvSeries s = load_csv_series(csv_file, time_column, time_column, "s");
  if (s.t_s.size() < 2) return 0;
  return (s.t_s.back() - s.t_s.front()) / static_cast<double>(s.t_s.size() - 1);
}

BlockType recorded_flight_block_type() {
  return BlockType{"recorded_flight", "replay",
                   "a vehicle played back from a recorded run or flight-test CSV (the views and network see it fly)",
                   kEquations, "file = \"../tests/data/sources/recorded_flight.csv\"\n",
                   [](const std::string& name, const Config& p, const LoadContext& load) {
                     const std::string file = p.string("file");
                     const std::filesystem::path path = resolve(file, load.scenario_dir);
                     std::error_code ec;
                     if (!std::filesystem::is_regular_file(path, ec))
                       p.fail("file", "a CSV file (relative to the scenario's folder)", "\"" + file + "\" (no such file: " + path.string() + ")");
                     return std::make_unique<RecordedFlight>(name, path, p.string("time_column", "time_s"),
                                                             p.number("start_s", 0.0, "s"), p.place("file"));
                   }};
}

}  // namespace pheagle
