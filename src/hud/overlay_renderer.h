#pragma once
// Draws 2D overlays in frame pixels: HUD frames (lines become thin quads,
// text is DejaVu Sans through stb_truetype, hud/truetype_font.h, or
// stb_easy_font's segment glyphs when the font file is absent) and the
// debug line. All
// geometry of a frame goes in one streamed buffer and one draw call; the
// vertex vector keeps its capacity, so steady-state frames do not allocate.
#include <string>
#include <vector>

#include "hud/hud_layout.h"
#include "render/gl_program.h"

namespace pheagle {

struct OverlayColor {
  float r = 0.25f, g = 1.0f, b = 0.35f, a = 1.0f;  // HUD green
};

class OverlayRenderer {
 public:
  explicit OverlayRenderer(const GlApi& gl);
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  void begin();
  void add_hud(const HudFrame& hud, const OverlayColor& color);
  void add_text(const char* text, Eigen::Vector2f pos_px, float scale, TextAlign align, const OverlayColor& color);
  // A filled rectangle (backgrounds for the debug line).
  void add_rect(Eigen::Vector2f a_px, Eigen::Vector2f b_px, const OverlayColor& color);
  // Draws everything added since begin() over the whole frame.
  void draw(int frame_w_px, int frame_h_px);

  // Text width in pixels at this scale (capitals 7 * scale px tall), in the
  // font the overlay draws with.
  static float text_width_px(const char* text, float scale);
  // True when the TrueType font was found (false: segment-font fallback).
  static bool has_truetype_font();

 private:
  struct Vertex {
    float x, y, r, g, b, a, u, v;  // u < 0: untextured
  };
  void add_line(const HudLine& l, const OverlayColor& c);
  void quad(Eigen::Vector2f p0, Eigen::Vector2f p1, Eigen::Vector2f p2, Eigen::Vector2f p3, const OverlayColor& c);

  const GlApi& gl_;
  GlProgram prog_;
  GlMesh mesh_;
  std::vector<Vertex> verts_;
  std::vector<char> glyph_buf_;
  unsigned font_texture_ = 0;  // GL name; 0 without the TrueType font
};

}  // namespace pheagle
