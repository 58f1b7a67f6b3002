#pragma once
// The HUD's text in a real font: a TrueType file (Debian's DejaVu Sans Bold,
// package fonts-dejavu-core) baked once by stb_truetype into a coverage
// atlas, printable ASCII only (all the HUD writes). Anti-aliased and
// proportional, it stays legible at 640x480 where the segment font's 1-px
// strokes broke up. When the file is missing, ok() is false and the overlay
// falls back to stb_easy_font's segment glyphs.
#include <cstdint>
#include <string>
#include <vector>

namespace pheagle {

class TrueTypeFont {
 public:
  // bake_px: the font's pixel height in the atlas (text is scaled from it).
  explicit TrueTypeFont(const std::string& ttf_path, float bake_px = 48.0f);
  bool ok() const { return !glyphs_.empty(); }

  int atlas_size_px() const { return kAtlas; }
  const std::vector<std::uint8_t>& coverage() const { return coverage_; }  // kAtlas^2, row-major

  // Width of text whose capitals are cap_px tall.
  float width_px(const char* text, float cap_px) const;

  struct Quad {
    float x0, y0, x1, y1;  // px, y down
    float u0, v0, u1, v1;  // atlas
  };
  // The glyph quads of text with its left end at x and its capitals centred
  // on y_mid; emit(const Quad&) is called per visible glyph. No allocation.
  template <typename Emit>
  void layout(const char* text, float x, float y_mid, float cap_px, Emit&& emit) const {
    const float k = cap_px / cap_height_px_;
    const float baseline = y_mid + 0.5f * cap_px;
    for (const char* c = text; *c != '\0'; ++c) {
      const Glyph* g = glyph(*c);
      if (g == nullptr) continue;
      if (g->x1 > g->x0) {
        emit(Quad{x + g->xoff * k, baseline + g->yoff * k, x + (g->xoff + float(g->x1 - g->x0)) * k,
                  baseline + (g->yoff + float(g->y1 - g->y0)) * k, float(g->x0) / kAtlas, float(g->y0) / kAtlas,
                  float(g->x1) / kAtlas, float(g->y1) / kAtlas});
      }
      x += g->xadvance * k;
    }
  }

 private:
  static constexpr int kAtlas = 512;
  struct Glyph {
    unsigned short x0, y0, x1, y1;  // atlas box
    float xoff, yoff, xadvance;     // at bake size
  };
  const Glyph* glyph(char c) const {
    const int i = static_cast<unsigned char>(c) - 32;
    return (i >= 0 && i < static_cast<int>(glyphs_.size())) ? &glyphs_[static_cast<std::size_t>(i)] : nullptr;
  }
  std::vector<Glyph> glyphs_;  // ' ' .. '~'
  std::vector<std::uint8_t> coverage_;
  float cap_height_px_ = 1.0f;  // of 'H' at bake size
};

// $PHEAGLE_HUD_FONT, else /usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf.
std::string default_hud_font_path();

}  // namespace pheagle
