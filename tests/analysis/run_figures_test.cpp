// The figures `pheagle run --plot` draws, drawn at the sizes it draws them
// and checked as images (issue 15, item 10): every y label inside its own
// panel's height (none running into the next, none cut at the page edge),
// the title from the scenario, legend names in the axis's unit, one colour a
// series across panels, and named damping rays on pole maps.
#include "analysis/run_figures.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "support/png_image.h"

#include "analysis/test_signals.h"
#include "support/svg_text.h"

namespace pheagle::analysis {
namespace {

namespace fs = std::filesystem;
using pheagle::testing::decode_png;
using pheagle::testing::has_text;
using pheagle::testing::Image;
using pheagle::testing::svg_texts;

bool dark(const Image& img, int x, int y) {
  const unsigned char* p = img.at(x, y);
  return p[0] + p[1] + p[2] < 3 * 110;
}

// A Navion-like recording: every standard longitudinal and lateral column.
std::map<std::string, std::vector<double>> navion_recording(std::vector<std::string>& columns) {
  columns = {"time_s",    "elevator_rad", "throttle", "vt_fps",  "alt_ft",  "alpha_rad", "theta_rad", "q_radps",
             "nz_g",      "aileron_rad",  "rudder_rad", "beta_rad", "phi_rad", "p_radps",  "r_radps",  "psi_rad"};
  std::map<std::string, std::vector<double>> d;
  for (int k = 0; k <= 500; ++k) {
    const double t = 0.02 * k;
    d["time_s"].push_back(t);
    for (std::size_t c = 1; c < columns.size(); ++c) {
      d[columns[c]].push_back(std::sin(0.3 * t * static_cast<double>(c)) * 0.05 + 1.0 + 0.01 * static_cast<double>(c));
    }
  }
  return d;
}

TEST(RunFigures, TitleFromTheScenarioAndLegendInTheAxisUnit) {
  std::vector<std::string> cols;
  const auto data = navion_recording(cols);
  const auto figs = run_figures("Navion 6-DOF: elevator step -2 deg at t = 1 s", cols, data);
  ASSERT_EQ(figs.size(), 2U);
  EXPECT_EQ(figs[0].plot.title, "Navion 6-DOF: elevator step -2 deg at t = 1 s: longitudinal");
  ASSERT_EQ(figs[0].plot.panels.size(), 8U);
  EXPECT_EQ(figs[0].plot.panels[5].y_label, "theta (deg)");
  EXPECT_EQ(figs[0].plot.panels[5].series[0].label, "theta_deg");
  EXPECT_EQ(figs[0].plot.panels[6].series[0].label, "q_degps");
  // Values converted with the label: rad -> deg.
  EXPECT_NEAR(figs[0].plot.panels[5].series[0].y[0], data.at("theta_rad")[0] * 180.0 / std::numbers::pi, 1e-9);
}

// At the size `run --plot` draws the 8-panel figure, each panel's y label is
// one dark run in the label column, separated from the next by blank rows,
// and nothing dark touches the page's outer edge.
TEST(RunFigures, YLabelsStayInsideTheirPanelsAndThePage) {
  const fs::path dir = test::scratch_dir("run_figures");
  std::vector<std::string> cols;
  const auto data = navion_recording(cols);
  const std::string title =
      "Navion 6-DOF validation: elevator step of -2 deg at t = 1 s from the SAD trim, a long title for a class";
  for (const RunFigure& f : run_figures(title, cols, data)) {
    SCOPED_TRACE(f.name);
    const fs::path png = dir / (f.name + ".png");
    plot_time_histories(f.plot, png, f.size);
    const Image img = decode_png(png);
    ASSERT_EQ(img.w, f.size.width_px);
    ASSERT_EQ(img.h, f.size.height_px);
    for (int y = 0; y < img.h; ++y) {
      for (int x : {0, 1, img.w - 2, img.w - 1}) ASSERT_FALSE(dark(img, x, y)) << "edge column " << x << " row " << y;
    }
    for (int x = 0; x < img.w; ++x) {
      for (int y : {0, 1, img.h - 2, img.h - 1}) ASSERT_FALSE(dark(img, x, y)) << "edge row " << y << " col " << x;
    }
    // The label column: left of the tick numbers (x < 4 % of the width),
    // over the panels (below the title: 9 % of the height from the top).
    // Rotated text has blank rows between its words (about 13 px here);
    // labels that ran together (main: "throttle elevator (deg)") were a word
    // space apart, so a label ends only at 20 blank rows (panels are 39 apart).
    const int band = img.w * 4 / 100;
    int runs = 0, blank = 1000;
    for (int y = img.h * 9 / 100; y < img.h; ++y) {
      bool any = false;
      for (int x = 2; x < band && !any; ++x) any = dark(img, x, y);
      if (any && blank >= 20) ++runs;
      blank = any ? 0 : blank + 1;
    }
    EXPECT_EQ(runs, static_cast<int>(f.plot.panels.size())) << "y labels run together";
    // The whole title, in the SVG's text.
    const fs::path svg = dir / (f.name + ".svg");
    plot_time_histories(f.plot, svg, f.size);
    EXPECT_TRUE(has_text(svg_texts(svg), title + ": " + f.name));
  }
  fs::remove_all(dir);
}

// Two runs, the second lacking a signal in the first panel: it keeps its
// colour in the second panel.
TEST(RunFigures, ASeriesKeepsItsColourAcrossPanels) {
  const fs::path dir = test::scratch_dir("run_figures_colour");
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
  TimeHistoryPlot p{"colours", "time (s)",
                    {{"alpha (deg)", {{"run B", t, {0, 1, 0, 1}}}},
                     {"q (deg/s)", {{"run A", t, {0, 1, 2, 3}}, {"run B", t, {3, 2, 1, 0}}}}}};
  plot_time_histories(p, dir / "c.png", {800, 600});
  const Image img = decode_png(dir / "c.png");
  // Series 0 of the palette (0, 114, 178) is "run B" in both panels; the top
  // panel has no orange (213, 94, 0) line, which "run B" would have got.
  const auto count_in_rows = [&](int r, int g, int b, int y0, int y1) {
    std::size_t n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < img.w; ++x) {
        const unsigned char* px = img.at(x, y);
        n += std::abs(px[0] - r) <= 12 && std::abs(px[1] - g) <= 12 && std::abs(px[2] - b) <= 12;
      }
    return n;
  };
  EXPECT_GT(count_in_rows(0, 114, 178, 0, img.h / 2), 100U);
  EXPECT_LT(count_in_rows(213, 94, 0, 0, img.h / 2), 20U);
  EXPECT_GT(count_in_rows(213, 94, 0, img.h / 2, img.h), 100U);
  fs::remove_all(dir);
}

TEST(RunFigures, DampingRaysAreNamed) {
  const fs::path dir = test::scratch_dir("run_figures_poles");
  ModeSet modes;
  modes.modes.push_back(describe_roots(ModeKind::ShortPeriod, {{-2.5, 2.59}, {-2.5, -2.59}}));
  modes.modes.push_back(describe_roots(ModeKind::Phugoid, {{-0.0171, 0.213}, {-0.0171, -0.213}}));
  const PoleMapPlot p = pole_map("poles", modes);
  plot_pole_map(p, dir / "p.svg");
  const auto texts = svg_texts(dir / "p.svg");
  for (double z : p.damping_lines) {
    EXPECT_TRUE(has_text(texts, fmt::format("= {:g}", z))) << z;  // "ζ = 0.2" (ζ decoded as '?')
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pheagle::analysis
