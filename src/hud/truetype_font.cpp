#include "hud/truetype_font.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

// stb is a SYSTEM include of pheagle_render (cmake/render_deps.cmake): its
// implementation compiles here without our warning flags applying.
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

namespace pheagle {

TrueTypeFont::TrueTypeFont(const std::string& ttf_path, float bake_px) {
  std::ifstream in(ttf_path, std::ios::binary);
  if (!in) return;
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (ttf.empty() || stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0)) == 0) return;
  coverage_.assign(static_cast<std::size_t>(kAtlas) * kAtlas, 0);
  std::vector<stbtt_bakedchar> baked(95);
  if (stbtt_BakeFontBitmap(ttf.data(), 0, bake_px, coverage_.data(), kAtlas, kAtlas, 32, 95, baked.data()) <= 0) {
    coverage_.clear();
    return;  // did not fit: no font rather than a cut one
  }
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  stbtt_GetCodepointBox(&info, 'H', &x0, &y0, &x1, &y1);
  cap_height_px_ = float(y1 - y0) * stbtt_ScaleForPixelHeight(&info, bake_px);
  for (const stbtt_bakedchar& b : baked) glyphs_.push_back({b.x0, b.y0, b.x1, b.y1, b.xoff, b.yoff, b.xadvance});
}

float TrueTypeFont::width_px(const char* text, float cap_px) const {
  float w = 0.0f;
  for (const char* c = text; *c != '\0'; ++c)
    if (const Glyph* g = glyph(*c)) w += g->xadvance;
  return w * cap_px / cap_height_px_;
}

std::string default_hud_font_path() {
  if (const char* env = std::getenv("PHEAGLE_HUD_FONT")) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
}

}  // namespace pheagle
