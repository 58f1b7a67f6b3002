#include "cab/cab_calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pheagle::cab {

ChannelCalibration calibration_from(const CalibrationReadings& r, bool centred, double dead_band,
                                    double min_travel_V) {
  ChannelCalibration c;
  const double low = std::min(r.at_min_V, r.at_max_V);
  const double high = std::max(r.at_min_V, r.at_max_V);
  if (high - low < 2 * min_travel_V)
    throw std::runtime_error(fmt::format("the control did not move: both ends read {:.3f} and {:.3f} V", r.at_min_V, r.at_max_V));
  const double centre = centred ? r.centre_V : 0.5 * (low + high);
  if (centre - low < min_travel_V || high - centre < min_travel_V)
    throw std::runtime_error(fmt::format("the centre ({:.3f} V) is not between the ends ({:.3f} .. {:.3f} V)", centre, low, high));
  c.calibration = {centre, low, high, dead_band};
  c.negate = r.at_max_V < r.at_min_V;
  return c;
}

namespace {

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> lines;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool starts_key(const std::string& line, const char* key) {
  return std::regex_search(line, std::regex(std::string("^\\s*") + key + "\\s*="));
}

}  // namespace

std::string with_calibration(std::string_view cab_text, int channel, const ChannelCalibration& c) {
  std::vector<std::string> lines = lines_of(cab_text);
  const std::regex table_header("^\\s*\\[");
  const std::regex channel_line("^\\s*channel\\s*=\\s*(\\d+)");
  // The [[ad]] table holding `channel = <channel>`: [begin, end).
  std::size_t begin = lines.size(), end = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!std::regex_search(lines[i], std::regex("^\\s*\\[\\[ad\\]\\]"))) continue;
    std::size_t j = i + 1;
    bool found = false;
    for (; j < lines.size() && !std::regex_search(lines[j], table_header); ++j) {
      std::smatch m;
      if (std::regex_search(lines[j], m, channel_line) && std::stoi(m[1]) == channel) found = true;
    }
    if (found) {
      begin = i;
      end = j;
      break;
    }
  }
  if (begin == lines.size()) throw std::runtime_error(fmt::format("the cab file has no [[ad]] with channel = {}", channel));
  const std::string cal = fmt::format("calibration = {{ centre_V = {:.4f}, ends_V = [{:.4f}, {:.4f}], dead_band = {} }}",
                                      c.calibration.centre_V, c.calibration.low_V, c.calibration.high_V, c.calibration.dead_band);
  const std::string neg = fmt::format("negate = {}", c.negate ? "true" : "false");
  bool wrote_cal = false, wrote_neg = false;
  for (std::size_t i = begin + 1; i < end; ++i) {
    if (starts_key(lines[i], "calibration")) { lines[i] = cal; wrote_cal = true; }
    if (starts_key(lines[i], "negate")) { lines[i] = neg; wrote_neg = true; }
  }
  // Keys not in the table yet go after its header.
  if (!wrote_neg) lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(begin) + 1, neg);
  if (!wrote_cal) lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(begin) + 1, cal);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace pheagle::cab
