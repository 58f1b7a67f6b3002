#include "fdm/sad_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "sim/input_file.h"
#include "sim/input_error.h"

namespace pheagle {

const std::array<SadEntry, kSadEntryCount> kSadEntries = {{
    {1, "Alt1", "ft", "trim altitude", &SadData::alt_ft},
    {2, "Density1", "slug/ft^3", "trim air density", &SadData::density_slugft3},
    {3, "U1", "ft/s", "trim forward speed", &SadData::u1_fps},
    {4, "Attitude1", "rad", "trim pitch attitude", &SadData::attitude_rad},
    {5, "S", "ft^2", "wing area", &SadData::wing_area_ft2},
    {6, "b", "ft", "wing span", &SadData::span_ft},
    {7, "c", "ft", "mean aerodynamic chord", &SadData::chord_ft},
    {8, "W", "lbf", "weight", &SadData::weight_lbf},
    {9, "Ixx", "slug-ft^2", "roll moment of inertia", &SadData::ixx_slugft2},
    {10, "Iyy", "slug-ft^2", "pitch moment of inertia", &SadData::iyy_slugft2},
    {11, "Izz", "slug-ft^2", "yaw moment of inertia", &SadData::izz_slugft2},
    {12, "Ixz", "slug-ft^2", "product of inertia x-z", &SadData::ixz_slugft2},
    {13, "CL1", "", "trim lift coefficient", &SadData::cl1},
    {14, "CD1", "", "trim drag coefficient", &SadData::cd1},
    {15, "CTX1", "", "trim thrust coefficient", &SadData::ctx1},
    {16, "Cm1", "", "trim pitching moment coefficient", &SadData::cm1},
    {17, "CmT1", "", "trim thrust pitching moment coefficient", &SadData::cmt1},
    {18, "Cmu", "", "pitching moment per u-hat", &SadData::cmu},
    {19, "Cma", "1/rad", "pitching moment per alpha", &SadData::cma_per_rad},
    {20, "Cmadot", "", "pitching moment per alphadot-hat", &SadData::cmadot_hat},
    {21, "Cmq", "", "pitching moment per q-hat", &SadData::cmq_hat},
    {22, "CmTu", "", "thrust pitching moment per u-hat", &SadData::cmtu},
    {23, "CmTa", "1/rad", "thrust pitching moment per alpha", &SadData::cmta_per_rad},
    {24, "CLu", "", "lift per u-hat", &SadData::clu},
    {25, "CLa", "1/rad", "lift per alpha", &SadData::cla_per_rad},
    {26, "CLadot", "", "lift per alphadot-hat", &SadData::cladot_hat},
    {27, "CLq", "", "lift per q-hat", &SadData::clq_hat},
    {28, "CDa", "1/rad", "drag per alpha", &SadData::cda_per_rad},
    {29, "CDu", "", "drag per u-hat", &SadData::cdu},
    {30, "CTXu", "", "thrust per u-hat", &SadData::ctxu},
    {31, "CLdE", "1/rad", "lift per elevator", &SadData::clde_per_rad},
    {32, "CDdE", "1/rad", "drag per elevator", &SadData::cdde_per_rad},
    {33, "CmdE", "1/rad", "pitching moment per elevator", &SadData::cmde_per_rad},
    {34, "Clbeta", "1/rad", "rolling moment per beta", &SadData::clbeta_per_rad},
    {35, "Clp", "", "rolling moment per p-hat", &SadData::clp_hat},
    {36, "Clr", "", "rolling moment per r-hat", &SadData::clr_hat},
    {37, "CldA", "1/rad", "rolling moment per aileron", &SadData::clda_per_rad},
    {38, "CldR", "1/rad", "rolling moment per rudder", &SadData::cldr_per_rad},
    {39, "Cnbeta", "1/rad", "yawing moment per beta", &SadData::cnbeta_per_rad},
    {40, "Cnp", "", "yawing moment per p-hat", &SadData::cnp_hat},
    {41, "Cnr", "", "yawing moment per r-hat", &SadData::cnr_hat},
    {42, "CndA", "1/rad", "yawing moment per aileron", &SadData::cnda_per_rad},
    {43, "CndR", "1/rad", "yawing moment per rudder", &SadData::cndr_per_rad},
    {44, "Cybeta", "1/rad", "side force per beta", &SadData::cybeta_per_rad},
    {45, "Cyp", "", "side force per p-hat", &SadData::cyp_hat},
    {46, "Cyr", "", "side force per r-hat", &SadData::cyr_hat},
    {47, "CydA", "1/rad", "side force per aileron", &SadData::cyda_per_rad},
    {48, "CydR", "1/rad", "side force per rudder", &SadData::cydr_per_rad},
}};

std::string describe_sad_entry(int number) {
  PHEAGLE_ASSERT(number >= 1 && number <= kSadEntryCount);
  const SadEntry& e = kSadEntries[static_cast<size_t>(number - 1)];
  std::string s = "entry " + std::to_string(number) + " " + std::string(e.symbol);
  if (!e.unit.empty()) s += " (" + std::string(e.unit) + ")";
  return s;
}

namespace {

struct RawEntry {
  int line;
  std::string token;
  double value;
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

// The whole token must be one number; from_chars stops early on "1.5x".
bool parse_number(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+'
  auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last;
}

std::string format_value(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

SadData parse_sad(std::string_view text, const std::string& origin) {
  std::vector<RawEntry> entries;
  entries.reserve(kSadEntryCount);
  int line_no = 0;
  int last_line = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (end == text.size() && line.empty()) break;  // nothing after the last newline
    last_line = line_no;

    size_t a = 0;
    while (a < line.size() && is_blank(line[a])) ++a;
    if (a == line.size() || line[a] == '#') continue;
    size_t b = a;
    while (b < line.size() && !is_blank(line[b])) ++b;
    std::string_view token = line.substr(a, b - a);

    const int number = static_cast<int>(entries.size()) + 1;
    const SourcePlace where{origin, line_no, static_cast<int>(a) + 1};
    if (number > kSadEntryCount)
      throw InputError(where, "entry " + std::to_string(number),
                       "exactly " + std::to_string(kSadEntryCount) + " entries",
                       "another value " + in_quotes(token) + " after entry 48 " +
                           std::string(kSadEntries.back().symbol));
    double v = 0;
    // A first entry that is no number at all is a file of another kind
    // (sad = "/etc/passwd"): refused without echoing what it holds.
    if (number == 1 && !parse_number(token, v))
      throw InputError(where, "SAD file", "48 numbers, one per line, the first " + describe_sad_entry(1),
                       "a first entry that is not a number (not shown: this is not a SAD file)");
    if (!parse_number(token, v) || !std::isfinite(v))
      throw InputError(where, describe_sad_entry(number), "a finite number", in_quotes(token));
    entries.push_back(RawEntry{line_no, std::string(token), v});
  }

  if (static_cast<int>(entries.size()) < kSadEntryCount) {
    const int missing = static_cast<int>(entries.size()) + 1;
    throw InputError(SourcePlace{origin, last_line, 0}, describe_sad_entry(missing),
                     "exactly " + std::to_string(kSadEntryCount) + " entries",
                     std::to_string(entries.size()) + " (the file ends before " +
                         describe_sad_entry(missing) + ")");
  }

  SadData d;
  static_assert(std::tuple_size_v<decltype(d.entry_line)> == kSadEntryCount);
  for (int i = 0; i < kSadEntryCount; ++i) {
    d.*kSadEntries[static_cast<size_t>(i)].field = entries[static_cast<size_t>(i)].value;
    d.entry_line[static_cast<size_t>(i)] = entries[static_cast<size_t>(i)].line;
  }

  auto fail_entry = [&](int number, const std::string& expected, const std::string& found) {
    const RawEntry& e = entries[static_cast<size_t>(number - 1)];
    throw InputError(SourcePlace{origin, e.line, 0}, describe_sad_entry(number), expected, found);
  };
  for (int number : {2, 3, 5, 6, 7, 8, 9, 10, 11}) {
    const RawEntry& e = entries[static_cast<size_t>(number - 1)];
    if (!(e.value > 0)) fail_entry(number, "a positive number", in_quotes(e.token));
  }

  // Triangle inequality: for any rigid body, each principal (and each
  // body-axis) moment of inertia is at most the sum of the other two.
  const double ix = d.ixx_slugft2, iy = d.iyy_slugft2, iz = d.izz_slugft2;
  struct Tri {
    int number;
    double self, other1, other2;
    const char* others;
  };
  for (const Tri& t : {Tri{9, ix, iy, iz, "Iyy + Izz"}, Tri{10, iy, ix, iz, "Ixx + Izz"},
                       Tri{11, iz, ix, iy, "Ixx + Iyy"}}) {
    if (t.self > t.other1 + t.other2)
      fail_entry(t.number, std::string("at most ") + t.others + " = " + format_value(t.other1 + t.other2) +
                               " (triangle inequality of inertia)",
                 in_quotes(entries[static_cast<size_t>(t.number - 1)].token));
  }
  // Positive definite tensor: the x-z minor Ixx Izz - Ixz^2 must be positive.
  if (!(d.ixz_slugft2 * d.ixz_slugft2 < ix * iz))
    fail_entry(12, "|Ixz| < sqrt(Ixx Izz) = " + format_value(std::sqrt(ix * iz)) +
                       " (positive definite inertia)",
               in_quotes(entries[11].token));
  return d;
}

SadData load_sad_file(const std::filesystem::path& path, const SourcePlace& named_at) {
  return parse_sad(read_input_file(path, "SAD file", kMaxSadInputBytes, named_at), path.string());
}

}  // namespace pheagle
