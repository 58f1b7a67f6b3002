#include "analysis/plot.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "support/png_image.h"

#include "analysis/root_locus.h"
#include "support/svg_text.h"
#include "analysis/test_signals.h"
#include "sim/input_error.h"

// The files are checked as images and documents, not against a stored
// snapshot: size, decoded dimensions, distinct colours (the palette's series
// colours must appear), and the SVG's text.
namespace pheagle::analysis {
namespace {

namespace fs = std::filesystem;

using pheagle::testing::Image;
using pheagle::testing::count_near;
using pheagle::testing::decode_png;
using pheagle::testing::has_text;
using pheagle::testing::svg_texts;

void expect_legible_png(const fs::path& file, int w, int h, std::size_t series) {
  ASSERT_TRUE(fs::exists(file));
  EXPECT_GT(fs::file_size(file), 20000U);
  const Image img = decode_png(file);
  ASSERT_EQ(img.w, w);
  ASSERT_EQ(img.h, h);
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::size_t white = count_near(img, 255, 255, 255);
  EXPECT_GT(white, pixels / 2);         // a white page...
  EXPECT_LT(white, pixels - pixels / 50);  // ...with more than 2 % drawn on it
  EXPECT_GT(count_near(img, 0, 0, 0), 2000U);  // axes and text
  // The first series colours of the Okabe-Ito palette.
  const int palette[3][3] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}};
  for (std::size_t i = 0; i < series && i < 3; ++i) {
    EXPECT_GT(count_near(img, palette[i][0], palette[i][1], palette[i][2]), 150U)
        << file << " series " << i;
  }
  std::set<unsigned> colours;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3) {
    colours.insert((img.rgb[i] << 16U) | (img.rgb[i + 1] << 8U) | img.rgb[i + 2]);
  }
  EXPECT_GT(colours.size(), 2 + series);
}

TimeHistoryPlot three_runs() {
  const auto u = test::thesis_chirp();
  std::vector<double> t(u.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = 0.02 * static_cast<double>(k);
  return {"Pitch sweep, three fidelity levels",
          "time (s)",
          {{"elevator (deg)", {{"chirp", t, u}}},
           {"pitch rate q (deg/s)",
            {{"transfer function", t, test::simulate_second_order(u, 0.02, 1.0, 6.0272, 0.68852)},
             {"state space", t, test::simulate_second_order(u, 0.02, 1.0, 3.6, 0.695)},
             {"6-DOF", t, test::simulate_second_order(u, 0.02, 1.1, 5.3, 0.5)}}}}};
}

TEST(Plot, TimeHistoriesPngAndSvg) {
  const fs::path dir = test::scratch_dir("plot_time");
  const TimeHistoryPlot p = three_runs();
  plot_time_histories(p, dir / "th.png");
  expect_legible_png(dir / "th.png", 1200, 800, 3);
  plot_time_histories(p, dir / "th.svg", {900, 600});
  const auto texts = svg_texts(dir / "th.svg");
  for (const char* s : {"Pitch sweep, three fidelity levels", "time (s)", "pitch rate q (deg/s)",
                        "elevator (deg)", "transfer function", "state space", "6-DOF"}) {
    EXPECT_TRUE(has_text(texts, s)) << s;
  }
  fs::remove_all(dir);
}

TEST(Plot, BodeWithCoherenceAndFit) {
  const fs::path dir = test::scratch_dir("plot_bode");
  FrequencyResponse r;
  r.freq_radps = log_grid(0.2, 12.0, 80);
  for (double w : r.freq_radps) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> h = 36.3271 / (s * s + 8.2998 * s + 36.3271);
    r.h.push_back(h);
    r.mag_db.push_back(20.0 * std::log10(std::abs(h)));
    r.phase_deg.push_back(std::arg(h) * 180.0 / 3.14159265358979);
    r.coherence.push_back(1.0 - 0.3 * w / 12.0);
  }
  LowOrderTf fit;
  fit.wn_radps = 6.0272;
  fit.zeta = 0.68852;
  const BodePlot p = bode_plot("C172 q / elevator", r, &fit);
  plot_bode(p, dir / "bode.png");
  expect_legible_png(dir / "bode.png", 1200, 900, 2);
  plot_bode(p, dir / "bode.svg");
  const auto texts = svg_texts(dir / "bode.svg");
  for (const char* s : {"C172 q / elevator", "magnitude (dB)", "phase (deg)", "frequency (rad/s)",
                        "coherence", "measured", "fit: wn 6.027 rad/s, zeta 0.6885"}) {
    EXPECT_TRUE(has_text(texts, s)) << s;
  }
  fs::remove_all(dir);
}

TEST(Plot, PoleMapAndRootLocus) {
  const fs::path dir = test::scratch_dir("plot_poles");
  ModeSet modes;
  modes.modes.push_back(describe_roots(ModeKind::ShortPeriod, {{-2.5, 2.59}, {-2.5, -2.59}}));
  modes.modes.push_back(describe_roots(ModeKind::Phugoid, {{-0.0171, 0.213}, {-0.0171, -0.213}}));
  modes.modes.push_back(describe_roots(ModeKind::Roll, {{-8.435, 0.0}}));
  PoleMapPlot p = pole_map("Navion poles", modes);
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2);
  a << 0.0, 1.0, -13.0, -5.0;  // short-period-like pair -2.5 +- 2.6j
  b << 0.0, 1.0;
  c << 0.0, 1.0;
  std::vector<double> gains;
  for (int i = 0; i <= 50; ++i) gains.push_back(0.2 * i);
  const auto branches = root_locus(a, b, c, gains);
  ASSERT_EQ(branches.size(), 2U);
  // Closed loop s^2 + (5 + k) s + 13: at k = 10 two real roots whose product is 13.
  EXPECT_NEAR(std::abs(branches[0].back().real() * branches[1].back().real()), 13.0, 1e-6);
  for (const auto& br : branches) p.loci.push_back({"rate feedback k 0..10", br});
  plot_pole_map(p, dir / "poles.png");
  expect_legible_png(dir / "poles.png", 1000, 800, 3);
  plot_pole_map(p, dir / "poles.svg");
  const auto texts = svg_texts(dir / "poles.svg");
  for (const char* s : {"Navion poles", "real (1/s)", "imaginary (rad/s)", "short period",
                        "phugoid", "roll (tau 0.119 s)", "rate feedback k 0..10"}) {
    EXPECT_TRUE(has_text(texts, s)) << s;
  }
  fs::remove_all(dir);
}

TEST(Plot, BadInputIsAnInputError) {
  const fs::path dir = test::scratch_dir("plot_bad");
  TimeHistoryPlot p = three_runs();
  EXPECT_THROW(plot_time_histories(p, dir / "th.jpg"), InputError);
  EXPECT_THROW(plot_time_histories(p, dir / "no_such_dir" / "th.png"), InputError);
  p.panels[0].series[0].y.pop_back();
  EXPECT_THROW(plot_time_histories(p, dir / "th.png"), InputError);
  EXPECT_THROW(plot_time_histories(TimeHistoryPlot{}, dir / "th.png"), InputError);
  EXPECT_THROW(plot_bode(BodePlot{}, dir / "b.png"), InputError);
  EXPECT_THROW(plot_pole_map(PoleMapPlot{}, dir / "p.png"), InputError);
  EXPECT_THROW(plot_time_histories(three_runs(), dir / "th.png", {10, 10}), InputError);
  // After refused input the next plot still works (no PLplot stream left open).
  plot_time_histories(three_runs(), dir / "ok.png");
  EXPECT_GT(fs::file_size(dir / "ok.png"), 20000U);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pheagle::analysis
