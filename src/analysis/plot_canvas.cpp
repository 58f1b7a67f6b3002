#include "analysis/plot_canvas.h"

#include <plplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "sim/finite_cast.h"
#include "sim/input_error.h"

namespace pheagle::analysis::plotting {
namespace {

// Text relative to PLplot's default height, which is large on a 1200 px page.
constexpr double kTextScale = 0.8;

std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

struct Rgb {
  PLINT r, g, b;
};
// Okabe & Ito (2008) colour-blind-safe palette, darkest first.
constexpr std::array<Rgb, 7> kPalette{{{0, 114, 178},
                                       {213, 94, 0},
                                       {0, 158, 115},
                                       {204, 121, 167},
                                       {230, 159, 0},
                                       {86, 180, 233},
                                       {0, 0, 0}}};

std::string driver_for(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return "pngcairo";
  if (ext == ".svg") return "svg";
  throw InputError(SourcePlace{file.string(), 0, 0}, "plot file extension", ".png or .svg",
                   ext.empty() ? "none" : ext);
}

// Text height (PLplot's plschr scale) at which `text` is at most `room_mm`
// long, between lo and hi: a label longer than its panel ran into the next
// panel's label ("throttle elevator (deg)") and off the page ("ileron").
// PLplot has no public string-length call, so the length is estimated from
// the code points at 0.65 of the text height each (the sans font's widest
// lower case letters are about that; a shade long errs on the safe side).
double fitting_scale(const std::string& text, double room_mm, double lo, double hi) {
  PLFLT def_mm = 0, ht_mm = 0;
  plgchr(&def_mm, &ht_mm);
  std::size_t code_points = 0;
  for (unsigned char c : text) code_points += (c & 0xC0U) != 0x80U ? 1U : 0U;
  const double len_mm = 0.65 * def_mm * hi * static_cast<double>(code_points);
  if (len_mm <= room_mm || len_mm <= 0.0) return hi;
  return std::max(lo, hi * room_mm / len_mm);
}

// Page size in mm (PLplot's subpage: the whole page here).
void page_mm(double& w_mm, double& h_mm) {
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgspa(&x0, &x1, &y0, &y1);
  w_mm = x1 - x0;
  h_mm = y1 - y0;
}

// A 1-2-5 tick step giving at most max_ticks intervals over span (at least 1).
double nice_step(double span, int max_ticks) {
  const double raw = span / std::max(1, max_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

}  // namespace

int series_colour(std::size_t i) { return 3 + static_cast<int>(i % kPalette.size()); }
int series_style(std::size_t i) { return 1 + static_cast<int>((i / kPalette.size()) % 8); }

Range range_of(const std::vector<const std::vector<double>*>& data, double pad) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto* v : data) {
    for (double x : *v) {
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  if (!std::isfinite(lo)) return {-1.0, 1.0};
  // A diverged run spans -1e308..1e308: hi - lo would overflow to inf and
  // PLplot's world-to-device scale with it. Held to a span that stays finite.
  constexpr double kMaxMagnitude = 1e300;
  lo = std::clamp(lo, -kMaxMagnitude, kMaxMagnitude);
  hi = std::clamp(hi, -kMaxMagnitude, kMaxMagnitude);
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) return {lo - 1.0, hi + 1.0};
  const double span = hi - lo;
  return {lo - pad * span, hi + pad * span};
}

std::string literal(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

Canvas::Canvas(const std::filesystem::path& file, int width_px, int height_px)
    : lock_(plplot_mutex()) {
  const std::string driver = driver_for(file);
  if (width_px < 200 || height_px < 150 || width_px > 10000 || height_px > 10000) {
    throw InputError(SourcePlace{file.string(), 0, 0}, "plot size px", "200x150 .. 10000x10000",
                     std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  {
    // PLplot exits the process if it cannot open the file: check first.
    std::ofstream probe(file, std::ios::trunc);
    if (!probe) throw InputError(SourcePlace{file.string(), 0, 0}, "cannot write the plot file");
  }
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev(driver.c_str());
  plsfnam(file.string().c_str());
  plspage(0.0, 0.0, width_px, height_px, 0, 0);
  plscolbg(255, 255, 255);
  plscmap0n(16);
  plscol0(kInk, 0, 0, 0);
  plscol0(kGrid, 215, 215, 215);
  for (std::size_t i = 0; i < kPalette.size(); ++i) {
    plscol0(series_colour(i), kPalette[i].r, kPalette[i].g, kPalette[i].b);
  }
  plinit();
  pladv(0);
  plschr(0.0, kTextScale);
}

Canvas::~Canvas() { plend1(); }

void Canvas::panel(double x0, double x1, double y0, double y1, Range x, Range y, bool log_x,
                   const std::string& x_label, const std::string& y_label,
                   const std::string& title, bool x_numbers) {
  plvpor(x0, x1, y0, y1);
  plwind(x.lo, x.hi, y.lo, y.hi);
  plcol0(kGrid);
  plwidth(1.0);
  pllsty(1);
  plbox(log_x ? "ghl" : "g", 0.0, 0, "g", 0.0, 0);
  plcol0(kInk);
  plwidth(1.5);
  // Log axes get 1-2-5 labels written here: PLplot labels decades only
  // ("10^0", "10^1"), too few for a 0.2..12 rad/s band.
  const std::string xopt = std::string("bcst") + (log_x ? "l" : "") + (x_numbers && !log_x ? "n" : "");
  // Tick labels no closer than about 1.5 text heights: PLplot's automatic
  // step crowded short panels ("1.3 1.2 1.1" printed over each other).
  double w_mm = 0, h_mm = 0;
  page_mm(w_mm, h_mm);
  const double panel_h_mm = (y1 - y0) * h_mm;
  PLFLT def_mm = 0, char_mm = 0;
  plgchr(&def_mm, &char_mm);
  const int max_ticks = std::max(1, static_cast<int>(panel_h_mm / (1.5 * char_mm)));
  plbox(xopt.c_str(), 0.0, 0, "bcnstv", nice_step(y.hi - y.lo, max_ticks), 0);
  if (log_x && x_numbers) {
    // Decades of a double's range only: a NaN or infinite axis end draws no labels.
    const int first_decade = clamped_int(std::floor(x.lo), -330, 330, 1);
    const int last_decade = clamped_int(std::ceil(x.hi), -330, 330, 0);
    for (int decade = first_decade; decade <= last_decade; ++decade) {
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, decade);
        const double pos = (std::log10(v) - x.lo) / (x.hi - x.lo);
        if (pos < -1e-9 || pos > 1.0 + 1e-9) continue;
        plmtex("b", 1.6, pos, 0.5, fmt::format("{:g}", v).c_str());
      }
    }
  }
  pllab(literal(x_label).c_str(), "", "");
  if (!y_label.empty()) {
    // As long as the panel is tall at most, so stacked labels never touch.
    const std::string text = literal(y_label);
    const double scale = fitting_scale(text, 0.95 * panel_h_mm, 0.35, kTextScale);
    plschr(0.0, scale);
    // pllab's distance (5 text heights at kTextScale), kept in mm at any scale.
    plmtex("l", 5.0 * kTextScale / scale, 0.5, 0.5, text.c_str());
    plschr(0.0, kTextScale);
  }
  if (!title.empty()) {
    // A long title shrinks to the page width rather than running off it.
    const std::string text = literal(title);
    const double scale = fitting_scale(text, 0.95 * w_mm, 0.5, 1.3);
    plschr(0.0, scale);
    // Centred on the page (pos is a fraction of the viewport x0..x1).
    plmtex("t", 1.5 * 1.3 / scale, (0.5 - x0) / (x1 - x0), 0.5, text.c_str());
    plschr(0.0, kTextScale);
  }
}

void Canvas::line(const std::vector<double>& x, const std::vector<double>& y, int colour,
                  int style, double width) {
  // PLplot draws NaN as a jump: split the line at non-finite points instead.
  plcol0(colour);
  pllsty(style);
  plwidth(width);
  std::vector<PLFLT> xs, ys;
  auto flush = [&] {
    if (xs.size() >= 2) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    xs.clear();
    ys.clear();
  };
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    } else {
      flush();
    }
  }
  flush();
  pllsty(1);
  plwidth(1.0);
}

void Canvas::points(const std::vector<double>& x, const std::vector<double>& y, int colour,
                    const std::string& glyph, double scale) {
  plcol0(colour);
  plschr(0.0, scale);
  plstring(static_cast<PLINT>(std::min(x.size(), y.size())), x.data(), y.data(), glyph.c_str());
  plschr(0.0, kTextScale);
}

void Canvas::text(double x, double y, const std::string& text, int colour, double just, double scale) {
  plcol0(colour);
  plschr(0.0, scale);
  plptex(x, y, 1.0, 0.0, just, literal(text).c_str());
  plschr(0.0, kTextScale);
}

Canvas::Corner Canvas::least_crowded_corner(const std::vector<const std::vector<double>*>& xs,
                                            const std::vector<const std::vector<double>*>& ys,
                                            Range x, Range y) {
  // Counts per corner box (legend-sized: 40 % wide, 35 % high), in the
  // order TopRight, BottomRight, BottomLeft, TopLeft.
  std::size_t count[4] = {0, 0, 0, 0};
  const double xw = x.hi - x.lo, yw = y.hi - y.lo;
  for (std::size_t s = 0; s < xs.size() && s < ys.size(); ++s) {
    const auto& vx = *xs[s];
    const auto& vy = *ys[s];
    for (std::size_t i = 0; i < vx.size() && i < vy.size(); ++i) {
      const double fx = (vx[i] - x.lo) / xw, fy = (vy[i] - y.lo) / yw;
      const bool right = fx > 0.6, left = fx < 0.4, top = fy > 0.65, bottom = fy < 0.35;
      if (right && top) ++count[0];
      if (right && bottom) ++count[1];
      if (left && bottom) ++count[2];
      if (left && top) ++count[3];
    }
  }
  int best = 0;
  for (int c = 1; c < 4; ++c)
    if (count[c] < count[best]) best = c;
  return static_cast<Corner>(best);
}

void Canvas::legend(const std::vector<LegendEntry>& entries, Corner corner) {
  if (entries.empty()) return;
  const auto n = entries.size();
  std::vector<PLINT> opt(n), text_colours(n), line_colours(n), line_styles(n), symbol_colours(n),
      symbol_numbers(n, 1), zeros(n, 0);
  std::vector<PLFLT> line_widths(n, 2.5), symbol_scales(n, 1.6), fzeros(n, 0.0);
  std::vector<std::string> texts(n);
  std::vector<const char*> text_ptrs(n), symbol_ptrs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& e = entries[i];
    opt[i] = e.style > 0 ? PL_LEGEND_LINE : PL_LEGEND_SYMBOL;
    text_colours[i] = kInk;
    line_colours[i] = symbol_colours[i] = e.colour;
    line_styles[i] = e.style > 0 ? e.style : 1;
    texts[i] = literal(e.text);
    text_ptrs[i] = texts[i].c_str();
    symbol_ptrs[i] = e.glyph.empty() ? "" : e.glyph.c_str();
  }
  PLFLT width = 0.0, height = 0.0;
  const bool right = corner == Corner::TopRight || corner == Corner::BottomRight;
  const bool top = corner == Corner::TopRight || corner == Corner::TopLeft;
  const PLINT position = (right ? PL_POSITION_RIGHT : PL_POSITION_LEFT) |
                         (top ? PL_POSITION_TOP : PL_POSITION_BOTTOM);
  plwidth(1.0);
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           position | PL_POSITION_INSIDE, 0.01, 0.02, 0.06, 0, kInk, 1,
           0, 0, static_cast<PLINT>(n), opt.data(), 0.8, 0.85, 1.8, 0.0, text_colours.data(),
           text_ptrs.data(), zeros.data(), zeros.data(), fzeros.data(), fzeros.data(),
           line_colours.data(), line_styles.data(), line_widths.data(), symbol_colours.data(),
           symbol_scales.data(), symbol_numbers.data(), symbol_ptrs.data());
}

}  // namespace pheagle::analysis::plotting
