#include "view/frame_renderer.h"

#include <cstdio>

#include "render/view_presets.h"

namespace pheagle {

FrameRenderer::FrameRenderer(GlContext& ctx, const Scenery& scenery, const AircraftModel* aircraft,
                             RenderSettings settings)
    : ctx_(ctx),
      scenery_(scenery),
      settings_(std::move(settings)),
      scene_(ctx.gl(), scenery, aircraft),
      overlay_(ctx.gl()) {
  if (settings_.views.empty()) settings_.views = parse_view_list("front");
  hud_.lines.reserve(1024);
  hud_.texts.reserve(256);
}

void FrameRenderer::set_views(std::vector<ViewConfig> views) {
  settings_.views = views.empty() ? parse_view_list("front") : std::move(views);
}

PinholeCamera FrameRenderer::camera(const VehicleSnapshot& s, std::size_t i) const {
  const ViewConfig& v = settings_.views.at(i);
  return PinholeCamera(camera_pose(s, v, scenery_.tower_eye_ned_ft),
                       viewport_in_frame(v, ctx_.width_px(), ctx_.height_px()));
}

void FrameRenderer::render(const VehicleSnapshot& s, const FrameTiming& timing, std::span<const VehicleSnapshot> others) {
  const GlApi& gl = ctx_.gl();
  const int w = ctx_.width_px(), h = ctx_.height_px();
  gl.Disable(GL_SCISSOR_TEST);
  gl.Viewport(0, 0, w, h);
  gl.DepthMask(GL_TRUE);
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);  // color: every pixel is drawn by the sky/ground pass

  overlay_.begin();
  bool hud_done = false;
  for (std::size_t i = 0; i < settings_.views.size(); ++i) {
    const ViewConfig& v = settings_.views[i];
    const PinholeCamera cam = camera(s, i);
    scene_.draw(cam, h, s, v.kind != ViewKind::kCockpit, settings_.passes, others);
    if (v.hud && settings_.hud != HudLayoutKind::kNone && (settings_.passes & kPassHud) && !hud_done) {
      compute_hud(settings_.hud, s, cam, &hud_);
      overlay_.add_hud(hud_, OverlayColor{});
      hud_done = true;
    }
  }
  if (!hud_done) hud_.clear();
  if (settings_.debug_line && (settings_.passes & kPassDebugLine)) {
    char line[160];
    std::snprintf(line, sizeof line, "T %.2f S   FRAME %.1f MS  %.0f FPS   STEP %.1f US%s", s.time_s,
                  timing.frame_ms, timing.fps, s.step_time_us, s.frozen ? "   FROZEN" : "");
    const float scale = std::max(1.0f, std::round(float(h) / 768.0f * 1.5f));
    const Eigen::Vector2f p(6, float(h) - 8 * scale);
    overlay_.add_rect(p + Eigen::Vector2f(-4, -6 * scale),
                      p + Eigen::Vector2f(OverlayRenderer::text_width_px(line, scale) + 4, 5 * scale),
                      OverlayColor{0, 0, 0, 0.45f});
    overlay_.add_text(line, p, scale, TextAlign::kLeft, OverlayColor{1.0f, 0.95f, 0.6f, 1.0f});
  }
  overlay_.draw(w, h);
}

void FrameRenderer::read_rgb_top_down(std::vector<std::uint8_t>* out) {
  const GlApi& gl = ctx_.gl();
  const int w = ctx_.width_px(), h = ctx_.height_px();
  // RGBA is the framebuffer's own format (Mesa's fast path); dropping alpha
  // and flipping to PNG's top-down order happen here, one pass.
  const std::size_t row_px = std::size_t(w);
  rgba_.resize(row_px * 4 * std::size_t(h));
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  out->resize(row_px * 3 * std::size_t(h));
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba_.data() + std::size_t(h - 1 - y) * row_px * 4;
    std::uint8_t* dst = out->data() + std::size_t(y) * row_px * 3;
    for (std::size_t x = 0; x < row_px; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

}  // namespace pheagle
