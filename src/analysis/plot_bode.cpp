// Bode plot with coherence: magnitude (dB), phase (deg) and gamma^2 against
// log frequency (rad/s), measured data and fitted models overlaid.
#include <cmath>

#include <fmt/format.h>

#include "analysis/plot.h"
#include "analysis/plot_canvas.h"
#include "sim/input_error.h"

namespace pheagle::analysis {

using plotting::Canvas;

BodeCurve measured_curve(const FrequencyResponse& r, std::string label) {
  return {std::move(label), r.freq_radps, r.mag_db, r.phase_deg, r.coherence};
}

BodeCurve model_curve(const LowOrderTf& m, const std::vector<double>& freq, std::string label) {
  BodeCurve c;
  c.label = std::move(label);
  c.freq_radps = freq;
  std::vector<double> phase;
  for (double w : freq) {
    const std::complex<double> h = m.eval(w);
    c.mag_db.push_back(20.0 * std::log10(std::abs(h)));
    phase.push_back(std::arg(h) * 180.0 / 3.14159265358979323846);
  }
  c.phase_deg = unwrap_deg(phase);
  return c;
}

BodePlot bode_plot(std::string title, const FrequencyResponse& measured, const LowOrderTf* fitted) {
  BodePlot p;
  p.title = std::move(title);
  p.curves.push_back(measured_curve(measured));
  if (fitted != nullptr) {
    std::string label;
    switch (fitted->kind) {
      case TfModelKind::Gain: label = fmt::format("fit: K {:.4g}", fitted->gain); break;
      case TfModelKind::FirstOrder:
        label = fmt::format("fit: K {:.4g}, T {:.4g} s", fitted->gain, fitted->t_s);
        break;
      case TfModelKind::SecondOrder:
        label = fmt::format("fit: wn {:.4g} rad/s, zeta {:.4g}", fitted->wn_radps, fitted->zeta);
        break;
      case TfModelKind::SecondOrderZero:
        label = fmt::format("fit: T_theta2 {:.4g} s, wn {:.4g} rad/s, zeta {:.4g}", fitted->t_theta2_s,
                            fitted->wn_radps, fitted->zeta);
        break;
    }
    if (fitted->delay_s > 0.0) label += fmt::format(", tau {:.3g} s", fitted->delay_s);
    // The model drawn over the measured band, densely.
    const auto grid = log_grid(measured.freq_radps.front(), measured.freq_radps.back(), 300);
    BodeCurve model = model_curve(*fitted, grid, label);
    // Align the model's phase branch with the data's at the first point.
    if (!measured.phase_deg.empty()) {
      const double shift =
          360.0 * std::round((measured.phase_deg.front() - model.phase_deg.front()) / 360.0);
      for (double& d : model.phase_deg) d += shift;
    }
    p.curves.push_back(std::move(model));
  }
  return p;
}

void plot_bode(const BodePlot& plot, const std::filesystem::path& file, PlotSize size) {
  if (plot.curves.empty()) throw InputError(SourcePlace{}, "Bode plot", "a curve", "none");
  std::vector<std::vector<double>> logw(plot.curves.size());
  std::vector<const std::vector<double>*> wref, mref, pref, cref;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    const auto& c = plot.curves[i];
    const std::size_t n = c.freq_radps.size();
    if (n < 2 || c.mag_db.size() != n || c.phase_deg.size() != n ||
        (!c.coherence.empty() && c.coherence.size() != n)) {
      throw InputError(SourcePlace{}, fmt::format("Bode curve '{}'", c.label),
                       "frequency, magnitude, phase (and coherence) of one length >= 2",
                       fmt::format("{}, {}, {}, {}", n, c.mag_db.size(), c.phase_deg.size(),
                                   c.coherence.size()));
    }
    for (double w : c.freq_radps) {
      if (!(w > 0.0)) {
        throw InputError(SourcePlace{}, "Bode frequency rad/s", "positive values",
                         fmt::format("{}", w));
      }
      logw[i].push_back(std::log10(w));
    }
    wref.push_back(&logw[i]);
    mref.push_back(&c.mag_db);
    pref.push_back(&c.phase_deg);
    if (!c.coherence.empty()) cref.push_back(&c.coherence);
  }
  const plotting::Range xr = plotting::range_of(wref, 0.0);
  Canvas canvas(file, size.width_px, size.height_px);
  // Magnitude 40 %, phase 33 %, coherence 27 % of the height.
  canvas.panel(0.11, 0.96, 0.60, 0.91, xr, plotting::range_of(mref), true, "", "magnitude (dB)",
               plot.title, false);
  std::vector<Canvas::LegendEntry> legend;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    canvas.line(logw[i], plot.curves[i].mag_db, plotting::series_colour(i),
                plot.curves[i].coherence.empty() ? 2 : 1, 2.0);
    legend.push_back({plot.curves[i].label, plotting::series_colour(i),
                      plot.curves[i].coherence.empty() ? 2 : 1, ""});
  }
  canvas.legend(legend, Canvas::Corner::BottomLeft);  // magnitudes fall to the right
  canvas.panel(0.11, 0.96, 0.33, 0.58, xr, plotting::range_of(pref), true, "", "phase (deg)", "",
               false);
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    canvas.line(logw[i], plot.curves[i].phase_deg, plotting::series_colour(i),
                plot.curves[i].coherence.empty() ? 2 : 1, 2.0);
  }
  canvas.panel(0.11, 0.96, 0.10, 0.31, xr, {0.0, 1.05}, true, "frequency (rad/s)",
               "coherence γ²", "");
  std::vector<Canvas::LegendEntry> coh_legend;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    if (plot.curves[i].coherence.empty()) continue;
    canvas.line(logw[i], plot.curves[i].coherence, plotting::series_colour(i), 1, 2.0);
  }
  if (plot.coherence_threshold >= 0.0) {
    canvas.line({xr.lo, xr.hi}, {plot.coherence_threshold, plot.coherence_threshold},
                plotting::kInk, 3, 1.5);
    coh_legend.push_back({fmt::format("fit threshold {:.2g}", plot.coherence_threshold),
                          plotting::kInk, 3, ""});
  }
  canvas.legend(coh_legend, Canvas::Corner::BottomRight);
}

}  // namespace pheagle::analysis
