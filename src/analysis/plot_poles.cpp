// Pole maps and root loci in the s-plane.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/plot.h"
#include "analysis/plot_canvas.h"
#include "sim/input_error.h"

namespace pheagle::analysis {

using plotting::Canvas;

PoleMapPlot pole_map(std::string title, const ModeSet& modes) {
  PoleMapPlot p;
  p.title = std::move(title);
  for (const auto& m : modes.modes) {
    std::string label(to_string(m.kind));
    for (char& ch : label) {
      if (ch == '_') ch = ' ';
    }
    if (m.oscillatory) {
      label += fmt::format(" (wn {:.3g} rad/s, zeta {:.3g})", m.wn_radps, m.zeta);
    } else if (m.roots.size() == 1 && m.roots[0] != 0.0) {
      label += fmt::format(" (tau {:.3g} s)", m.tau_s);
    }
    p.pole_sets.push_back({label, m.roots, false});
  }
  return p;
}

void plot_pole_map(const PoleMapPlot& plot, const std::filesystem::path& file, PlotSize size) {
  if (plot.pole_sets.empty() && plot.loci.empty()) {
    throw InputError(SourcePlace{}, "pole map", "poles or locus branches", "none");
  }
  std::vector<std::vector<double>> re, im;
  auto add = [&](const std::vector<std::complex<double>>& pts) {
    std::vector<double> r, i;
    for (const auto& z : pts) {
      r.push_back(z.real());
      i.push_back(z.imag());
    }
    re.push_back(std::move(r));
    im.push_back(std::move(i));
  };
  for (const auto& s : plot.pole_sets) add(s.poles);
  for (const auto& b : plot.loci) add(b.points);
  std::vector<const std::vector<double>*> rr, ii;
  for (auto& v : re) rr.push_back(&v);
  for (auto& v : im) ii.push_back(&v);
  static const std::vector<double> origin{0.0};
  rr.push_back(&origin);  // keep the imaginary axis in view
  ii.push_back(&origin);
  plotting::Range xr = plotting::range_of(rr, 0.08);
  plotting::Range yr = plotting::range_of(ii, 0.08);
  // Symmetric imaginary axis: conjugate pairs mirror about it.
  const double ymax = std::max(std::abs(yr.lo), std::abs(yr.hi));
  yr = {-ymax, ymax};

  Canvas canvas(file, size.width_px, size.height_px);
  canvas.panel(0.11, 0.96, 0.10, 0.91, xr, yr, false, "real (1/s)", "imaginary (rad/s)",
               plot.title);
  canvas.line({xr.lo, xr.hi}, {0.0, 0.0}, plotting::kInk, 1, 1.0);
  canvas.line({0.0, 0.0}, {yr.lo, yr.hi}, plotting::kInk, 1, 1.0);
  // Constant-damping rays: s = r (-zeta +- j sqrt(1 - zeta^2)).
  const double reach = std::hypot(std::min(xr.lo, 0.0), ymax);
  for (std::size_t i = 0; i < plot.damping_lines.size(); ++i) {
    const double zeta = plot.damping_lines[i];
    if (!(zeta > 0.0 && zeta < 1.0)) continue;
    const double c = -zeta * reach, s = std::sqrt(1.0 - zeta * zeta) * reach;
    canvas.line({0.0, c}, {0.0, s}, plotting::kGrid, 3, 1.2);
    canvas.line({0.0, c}, {0.0, -s}, plotting::kGrid, 3, 1.2);
    // Named inside the window, each at its own height so that rays close
    // together near the imaginary axis do not print over each other (an
    // unlabelled fan of rays does not say which damping is which).
    const double at = 0.92 - 0.14 * static_cast<double>(i);  // fraction of the window
    double f = at;
    if (c < 0.0 && xr.lo < 0.0) f = std::min(f, at * xr.lo / c);
    if (s > 0.0) f = std::min(f, at * yr.hi / s);
    canvas.text(c * f, s * f, fmt::format("ζ = {:g} ", zeta), plotting::kInk, 1.0, 0.6);
  }
  std::vector<Canvas::LegendEntry> legend;
  std::size_t colour = 0;
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < plot.loci.size(); ++i) {
    const auto& b = plot.loci[i];
    const std::size_t k = plot.pole_sets.size() + i;
    // Branches sharing a label share a colour and one legend entry.
    std::size_t idx = seen.size();
    for (std::size_t j = 0; j < seen.size(); ++j) {
      if (seen[j] == b.label) idx = j;
    }
    if (idx == seen.size()) {
      seen.push_back(b.label);
      legend.push_back({b.label, plotting::series_colour(colour + idx), 1, ""});
    }
    canvas.line(re[k], im[k], plotting::series_colour(colour + idx), 1, 1.8);
  }
  colour += seen.size();
  for (std::size_t i = 0; i < plot.pole_sets.size(); ++i) {
    const auto& s = plot.pole_sets[i];
    const std::string glyph = s.zeros ? "○" : "×";
    const int col = plotting::series_colour(colour + i);
    canvas.points(re[i], im[i], col, glyph, 1.7);
    legend.push_back({s.label, col, 0, glyph});
  }
  canvas.legend(legend, Canvas::least_crowded_corner(rr, ii, xr, yr));
}

}  // namespace pheagle::analysis
