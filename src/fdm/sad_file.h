#pragma once
// SAD files (Standard Aircraft Data): the 48 numbers that describe one
// aircraft at one trim point for the nonlinear 6-DOF (thesis, Appendix
// "SAD file: Navion.tsf").
//
// Format, one entry per line, in the order of kSadEntries below:
//     <value> <free text comment to the end of the line>
// The first whitespace-separated token of a line is the value; everything
// after it is a comment and is ignored. Blank lines and lines whose first
// non-blank character is '#' are skipped (they carry no entry), so a file may
// have a header. Anything else is an entry.
//
// Checks (each failure is an InputError "file:line: entry N NAME (UNIT):
// expected ..., found ..."):
//   - exactly 48 entries (too few names the missing entry at the end of the
//     file; too many names the 49th line);
//   - every value is one finite number written as a whole token ("1.5x",
//     "nan", "inf" are rejected);
//   - density, trim speed U1, weight, wing area, span, chord, Ixx, Iyy, Izz
//     are positive; Ixz may be zero or negative;
//   - Ixx, Iyy, Izz each no larger than the sum of the other two (the
//     triangle inequality every rigid body's inertia satisfies), and
//     Ixz^2 < Ixx Izz (the inertia tensor is positive definite).
//
// Entries 1-4 (altitude, density, U1, attitude) are the SAD's trim point: the
// coefficients are linear about it, with alpha measured from trim (CL1 is the
// lift coefficient at alpha = 0). Hatted rates: p-hat = p b/2V, q-hat =
// q c/2V, r-hat = r b/2V, alphadot-hat = alphadot c/2V; u-hat = (V - U1)/U1.
// Angles and deflections in radians.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "sim/input_error.h"

namespace pheagle {

// Immutable model data, one field per entry, names carrying units.
struct SadData {
  // Trim point (entries 1-4).
  double alt_ft = 0;               // 1
  double density_slugft3 = 0;      // 2
  double u1_fps = 0;               // 3  trim forward speed U1
  double attitude_rad = 0;         // 4  trim pitch attitude theta1
  // Geometry and mass (5-12).
  double wing_area_ft2 = 0;        // 5  S
  double span_ft = 0;              // 6  b
  double chord_ft = 0;             // 7  c (mean aerodynamic chord)
  double weight_lbf = 0;           // 8
  double ixx_slugft2 = 0;          // 9
  double iyy_slugft2 = 0;          // 10
  double izz_slugft2 = 0;          // 11
  double ixz_slugft2 = 0;          // 12
  // Trim coefficients (13-17).
  double cl1 = 0;                  // 13 trim lift coefficient
  double cd1 = 0;                  // 14 trim drag coefficient
  double ctx1 = 0;                 // 15 trim thrust coefficient
  double cm1 = 0;                  // 16 trim pitching moment coefficient
  double cmt1 = 0;                 // 17 trim thrust pitching moment coefficient
  // Longitudinal derivatives (18-33).
  double cmu = 0;                  // 18 per u-hat
  double cma_per_rad = 0;          // 19
  double cmadot_hat = 0;           // 20 per alphadot-hat
  double cmq_hat = 0;              // 21 per q-hat
  double cmtu = 0;                 // 22 per u-hat
  double cmta_per_rad = 0;         // 23
  double clu = 0;                  // 24 per u-hat
  double cla_per_rad = 0;          // 25
  double cladot_hat = 0;           // 26
  double clq_hat = 0;              // 27
  double cda_per_rad = 0;          // 28
  double cdu = 0;                  // 29
  double ctxu = 0;                 // 30
  double clde_per_rad = 0;         // 31
  double cdde_per_rad = 0;         // 32
  double cmde_per_rad = 0;         // 33
  // Lateral-directional derivatives (34-48).
  double clbeta_per_rad = 0;       // 34 rolling moment
  double clp_hat = 0;              // 35
  double clr_hat = 0;              // 36
  double clda_per_rad = 0;         // 37
  double cldr_per_rad = 0;         // 38
  double cnbeta_per_rad = 0;       // 39
  double cnp_hat = 0;              // 40
  double cnr_hat = 0;              // 41
  double cnda_per_rad = 0;         // 42
  double cndr_per_rad = 0;         // 43
  double cybeta_per_rad = 0;       // 44
  double cyp_hat = 0;              // 45
  double cyr_hat = 0;              // 46
  double cyda_per_rad = 0;         // 47
  double cydr_per_rad = 0;         // 48
  // The line each entry was written on (entry n at [n - 1]), so a check made
  // later (the SAD's atmosphere from entries 1-2) names the file's line.
  std::array<int, 48> entry_line{};
};

inline constexpr int kSadEntryCount = 48;

// One entry's meaning, for messages and `pheagle help`.
struct SadEntry {
  int number;                // 1-based, as in the file
  std::string_view symbol;   // "Ixz"
  std::string_view unit;     // "slug-ft^2", "1/rad", "" (dimensionless)
  std::string_view meaning;  // "product of inertia (x-z)"
  double SadData::*field;
};

// The 48 entries in file order.
extern const std::array<SadEntry, kSadEntryCount> kSadEntries;

// "entry 12 Ixz (slug-ft^2)": how messages name an entry.
std::string describe_sad_entry(int number);

// Parses SAD text; `origin` names the text in messages (usually its path).
// Throws InputError on any failed check.
SadData parse_sad(std::string_view text, const std::string& origin);

// Reads and parses a file; InputError when it cannot be read.
// named_at: where the path was written (the scenario's sad key), for messages.
SadData load_sad_file(const std::filesystem::path& path, const SourcePlace& named_at = {});

}  // namespace pheagle
