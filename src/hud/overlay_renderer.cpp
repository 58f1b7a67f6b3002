#include "hud/overlay_renderer.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include <cstring>

#include "hud/truetype_font.h"
#include "render/scene_shaders.h"

namespace pheagle {
namespace {
using V2 = Eigen::Vector2f;
constexpr float kCapHeight = 7.0f;  // stb_easy_font glyph height in its units

// Loaded once for the process and never changed (fonts do not change while
// flying); every renderer uploads its own texture of it.
const TrueTypeFont& hud_font() {
  static const TrueTypeFont font(default_hud_font_path());
  return font;
}
}  // namespace

OverlayRenderer::OverlayRenderer(const GlApi& gl)
    : gl_(gl),
      prog_(gl, shaders::kOverlayVs, shaders::kOverlayFs, {"a_px", "a_color", "a_uv"}, "overlay"),
      mesh_(gl, {2, 4, 2}),
      glyph_buf_(64 * 1024) {
  verts_.reserve(16384);
  const TrueTypeFont& font = hud_font();
  if (font.ok()) {
    // White texels whose alpha is the glyph coverage; mipmapped, so small
    // HUD text is filtered rather than aliased.
    const int n = font.atlas_size_px();
    std::vector<unsigned char> rgba(static_cast<std::size_t>(n) * n * 4, 255);
    for (std::size_t i = 0; i < font.coverage().size(); ++i) rgba[4 * i + 3] = font.coverage()[i];
    font_texture_ = make_texture(gl_, n, n, rgba.data(), false, 1.0f, true);
  }
}

OverlayRenderer::~OverlayRenderer() {
  if (font_texture_ != 0) gl_.DeleteTextures(1, &font_texture_);
}

bool OverlayRenderer::has_truetype_font() { return hud_font().ok(); }

void OverlayRenderer::begin() { verts_.clear(); }

void OverlayRenderer::quad(V2 p0, V2 p1, V2 p2, V2 p3, const OverlayColor& c) {
  for (const V2& p : {p0, p1, p2, p0, p2, p3}) verts_.push_back(Vertex{p.x(), p.y(), c.r, c.g, c.b, c.a, -1.0f, -1.0f});
}

void OverlayRenderer::add_line(const HudLine& l, const OverlayColor& c) {
  V2 d = l.b - l.a;
  const float len = d.norm();
  if (len < 1e-4f) return;
  d /= len;
  const V2 n(-d.y(), d.x());
  const float h = 0.5f * l.width_px;
  // Extend the ends by half the width so joined segments meet without notches.
  const V2 a = l.a - h * d, b = l.b + h * d;
  quad(a - h * n, b - h * n, b + h * n, a + h * n, c);
}

void OverlayRenderer::add_rect(V2 a, V2 b, const OverlayColor& c) { quad(a, V2(b.x(), a.y()), b, V2(a.x(), b.y()), c); }

float OverlayRenderer::text_width_px(const char* text, float scale) {
  if (hud_font().ok()) return hud_font().width_px(text, kCapHeight * scale);
  // stb counts the trailing advance; drop the last column of spacing.
  return (float(stb_easy_font_width(const_cast<char*>(text))) - 1.0f) * scale;
}

void OverlayRenderer::add_text(const char* text, V2 pos, float scale, TextAlign align, const OverlayColor& c) {
  const float w = text_width_px(text, scale);
  float x0 = pos.x();
  if (align == TextAlign::kCenter) x0 -= 0.5f * w;
  if (align == TextAlign::kRight) x0 -= w;
  if (font_texture_ != 0) {
    hud_font().layout(text, x0, pos.y(), kCapHeight * scale, [&](const TrueTypeFont::Quad& q) {
      const Vertex v[4] = {{q.x0, q.y0, c.r, c.g, c.b, c.a, q.u0, q.v0},
                           {q.x1, q.y0, c.r, c.g, c.b, c.a, q.u1, q.v0},
                           {q.x1, q.y1, c.r, c.g, c.b, c.a, q.u1, q.v1},
                           {q.x0, q.y1, c.r, c.g, c.b, c.a, q.u0, q.v1}};
      for (int k : {0, 1, 2, 0, 2, 3}) verts_.push_back(v[k]);
    });
    return;
  }
  const float y0 = pos.y() - 0.5f * kCapHeight * scale;
  unsigned char col[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0, 0, const_cast<char*>(text), col, glyph_buf_.data(), int(glyph_buf_.size()));
  // stb vertex: x, y, z floats + 4 color bytes; 4 vertices a quad.
  for (int q = 0; q < quads; ++q) {
    V2 p[4];
    for (int k = 0; k < 4; ++k) {
      float xy[2];
      std::memcpy(xy, glyph_buf_.data() + (q * 4 + k) * 16, sizeof xy);
      p[k] = V2(x0 + xy[0] * scale, y0 + xy[1] * scale);
    }
    quad(p[0], p[1], p[2], p[3], c);
  }
}

void OverlayRenderer::add_hud(const HudFrame& hud, const OverlayColor& color) {
  for (const HudLine& l : hud.lines) add_line(l, color);
  for (const HudText& t : hud.texts) add_text(t.text.c_str(), t.pos_px, t.scale, t.align, color);
}

void OverlayRenderer::draw(int w, int h) {
  if (verts_.empty()) return;
  gl_.Viewport(0, 0, w, h);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  prog_.use();
  gl_.Uniform2f(prog_.uniform("u_size_px"), float(w), float(h));
  if (font_texture_ != 0) {
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, font_texture_);
    gl_.Uniform1i(prog_.uniform("u_font"), 0);
  }
  mesh_.upload(verts_.data(), verts_.size(), /*stream=*/true);
  mesh_.draw();
  gl_.Disable(GL_BLEND);
}

}  // namespace pheagle
