#pragma once
// One frame: every view of the layout (scene, aircraft model outside the
// cockpit, HUD over the views that carry it) and the debug line, drawn into
// the current context's framebuffer. The same code serves the window and
// off-screen backends: it sees only GlContext.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hud/hud_layout.h"
#include "hud/overlay_renderer.h"
#include "render/aircraft_model.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/render_passes.h"
#include "render/scene_renderer.h"
#include "render/scenery.h"

namespace pheagle {

struct RenderSettings {
  std::vector<ViewConfig> views;  // empty: "front"
  HudLayoutKind hud = HudLayoutKind::kFull;
  bool debug_line = true;  // frame time, sim time, step time
  unsigned passes = kAllPasses;  // RenderPass bits
};

// Timing shown in the debug line, measured by whoever runs the loop.
struct FrameTiming {
  double frame_ms = 0;   // render + read back (or swap) of the previous frame
  double fps = 0;        // frames per wall-clock second, smoothed
};

class FrameRenderer {
 public:
  // scenery and aircraft must outlive the renderer; aircraft may be null.
  FrameRenderer(GlContext& ctx, const Scenery& scenery, const AircraftModel* aircraft, RenderSettings settings);

  // `others`: other aircraft to draw with the model (DIS entities), in every view.
  void render(const VehicleSnapshot& s, const FrameTiming& timing = {}, std::span<const VehicleSnapshot> others = {});
  // glReadPixels of the whole frame, as RGB rows from the top (PNG order).
  void read_rgb_top_down(std::vector<std::uint8_t>* out);

  // The cameras of each view for this snapshot and the current frame size.
  PinholeCamera camera(const VehicleSnapshot& s, std::size_t view_index) const;
  const RenderSettings& settings() const { return settings_; }
  // Swaps the HUD symbology between frames (the window's H key).
  void set_hud_layout(HudLayoutKind kind) { settings_.hud = kind; }
  // Changes the views between frames (the window's V key) without building
  // the scene again: a new FrameRenderer regenerates every texture (about
  // 0.3 s of CPU, a visible hitch).
  void set_views(std::vector<ViewConfig> views);
  // The HUD layout drawn in the last frame (the first view with a HUD).
  const HudFrame& last_hud() const { return hud_; }
  std::size_t triangle_count() const { return scene_.triangle_count(); }

 private:
  GlContext& ctx_;
  const Scenery& scenery_;
  RenderSettings settings_;
  SceneRenderer scene_;
  OverlayRenderer overlay_;
  HudFrame hud_;
  std::vector<std::uint8_t> rgba_;  // read-back scratch, reused
};

}  // namespace pheagle
