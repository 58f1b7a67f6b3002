// The HUD's TrueType text (issue 15, item 13): DejaVu Sans Bold baked by
// stb_truetype, proportional and sized by its capitals, legible at 640x480;
// the segment font only when the file is absent.
#include "hud/truetype_font.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "hud/overlay_renderer.h"
#include "render/png_io.h"
#include "render_test_util.h"

namespace pheagle {
namespace {

using namespace test;

TEST(TrueTypeFont, DejaVuBakesProportionalGlyphsSizedByTheirCapitals) {
  const TrueTypeFont font(default_hud_font_path());
  ASSERT_TRUE(font.ok()) << default_hud_font_path() << " (Debian: fonts-dejavu-core)";
  // Proportional: four i's are far narrower than four M's (a segment font's
  // cells are one width).
  EXPECT_LT(font.width_px("iiii", 20.0f), 0.6f * font.width_px("MMMM", 20.0f));
  // The 'H' quad is as tall as the capitals asked for, centred on y_mid.
  int quads = 0;
  font.layout("H", 10.0f, 100.0f, 20.0f, [&](const TrueTypeFont::Quad& q) {
    ++quads;
    EXPECT_NEAR(q.y1 - q.y0, 20.0f, 2.5f);  // the glyph box has a pixel of padding
    EXPECT_NEAR(0.5f * (q.y0 + q.y1), 100.0f, 1.5f);
    EXPECT_GT(q.u1, q.u0);
  });
  EXPECT_EQ(quads, 1);
  // A space advances without a quad.
  quads = 0;
  font.layout(" ", 0.0f, 0.0f, 20.0f, [&](const TrueTypeFont::Quad&) { ++quads; });
  EXPECT_EQ(quads, 0);
  // The atlas holds coverage (anti-aliased: values between 0 and 255).
  int partial = 0;
  for (auto v : font.coverage()) partial += (v > 20 && v < 235) ? 1 : 0;
  EXPECT_GT(partial, 1000);
}

TEST(TrueTypeFont, AMissingFileMeansTheSegmentFallback) {
  const TrueTypeFont font("/nonexistent/font.ttf");
  EXPECT_FALSE(font.ok());
  EXPECT_EQ(font.width_px("ABC", 10.0f), 0.0f);
}

// At 640x480 every HUD string has HUD-green pixels in its box, drawn in the
// TrueType font (the frame is written for a reader to look at).
TEST(TrueTypeFont, HudTextAt640x480) {
  ASSERT_TRUE(OverlayRenderer::has_truetype_font());
  OffscreenScene scene(bare_scenery(false), front_only(HudLayoutKind::kFull), 640, 480);
  VehicleSnapshot s;
  s.north_ft = -20000;
  s.alt_ft = 3000;
  s.theta_rad = 3 * kDeg;
  s.vt_fps = 250;
  s.vnorth_fps = 250;
  const RgbImage img = scene.render(s);
  write_png_rgb((std::filesystem::temp_directory_path() / "pheagle_hud_640x480.png").string(), img.w, img.h,
                img.px.data());
  const HudFrame& hud = scene.renderer.last_hud();
  ASSERT_FALSE(hud.texts.empty());
  for (const HudText& t : hud.texts) {
    const float w = OverlayRenderer::text_width_px(t.text.c_str(), t.scale);
    float cx = t.pos_px.x();
    if (t.align == TextAlign::kLeft) cx += w / 2;
    if (t.align == TextAlign::kRight) cx -= w / 2;
    int green = 0;
    for (int y = int(t.pos_px.y() - 4 * t.scale); y <= int(t.pos_px.y() + 4 * t.scale); ++y)
      for (int x = int(cx - w / 2 - 1); x <= int(cx + w / 2 + 1); ++x)
        if (x >= 0 && y >= 0 && x < img.w && y < img.h && is_hud_green(img.at(x, y))) ++green;
    EXPECT_GT(green, 5) << t.text;
  }
}

}  // namespace
}  // namespace pheagle
