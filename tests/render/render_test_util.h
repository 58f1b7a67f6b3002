#pragma once
// Helpers for the image tests: a bare scenery (no haze, nothing but ground,
// sky and optionally the runway), rendering a snapshot off-screen, and pixel
// classes. The expectations in the tests come from the camera geometry
// written out in each test, not from stored images.
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "view/frame_renderer.h"
#include "render/osmesa_context.h"
#include "render/view_presets.h"

namespace pheagle::test {

constexpr double kDeg = M_PI / 180.0;

inline Scenery bare_scenery(bool with_runway) {
  Scenery s;
  s.name = "test";
  s.sky.visibility_ft = 1e9;   // no haze: a sharp horizon
  s.sky.sun_azimuth_deg = 180; // behind a north-looking camera
  s.sky.sun_elevation_deg = 30;
  if (with_runway) s.runways.push_back(RunwayDef{"36", 0, 0, 0, 3000, 100});
  return s;
}

struct RgbImage {
  int w = 0, h = 0;
  std::vector<std::uint8_t> px;
  const std::uint8_t* at(int x, int y) const { return px.data() + (std::size_t(y) * w + x) * 3; }
};

// One OSMesa context + renderer per call: simple, and each test stands alone.
struct OffscreenScene {
  OffscreenScene(const Scenery& sc, RenderSettings rs, int w, int h)
      : scenery(sc), ctx(w, h), renderer(ctx, scenery, nullptr, std::move(rs)) {}
  RgbImage render(const VehicleSnapshot& s) {
    renderer.render(s);
    RgbImage img{ctx.width_px(), ctx.height_px(), {}};
    renderer.read_rgb_top_down(&img.px);
    return img;
  }
  Scenery scenery;
  OsmesaContext ctx;
  FrameRenderer renderer;
};

inline RenderSettings front_only(HudLayoutKind hud = HudLayoutKind::kNone) {
  RenderSettings rs;
  rs.views = parse_view_list("front");
  rs.hud = hud;
  rs.debug_line = false;
  return rs;
}

// Sky is blue-dominant; grass green-dominant; asphalt and paint gray.
inline bool is_sky(const std::uint8_t* p) { return p[2] > p[1] + 5; }
inline bool is_gray(const std::uint8_t* p) {
  return std::abs(p[0] - p[1]) < 14 && std::abs(p[1] - p[2]) < 14 && !is_sky(p);
}
inline bool is_hud_green(const std::uint8_t* p) { return p[1] > 200 && p[0] < 140 && p[2] < 160; }

// Rows of sky from the top of column x (the horizon's image row there).
inline double sky_rows(const RgbImage& img, int x) {
  int n = 0;
  while (n < img.h && is_sky(img.at(x, n))) ++n;
  return n;
}

// Least-squares line y = a + b x through points.
struct LineFit {
  double a = 0, b = 0;
};
inline LineFit fit_line(const std::vector<double>& xs, const std::vector<double>& ys) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    sx += xs[i];
    sy += ys[i];
    sxx += xs[i] * xs[i];
    sxy += xs[i] * ys[i];
  }
  LineFit f;
  f.b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  f.a = (sy - f.b * sx) / n;
  return f;
}

}  // namespace pheagle::test
