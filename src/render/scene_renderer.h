#pragma once
// Draws the out-the-window scene of one view into the current framebuffer:
// sky and ground (two polygons cut along the horizon, shaded per pixel),
// ground decals (runways, pavement),
// lit objects (buildings, tower, trees, hills) and the aircraft model.
// Holds the GPU copies of one scenery; create on the thread whose context is
// current, and use only there.
#include <memory>

#include <span>

#include "render/aircraft_model.h"
#include "render/camera.h"
#include "render/gl_program.h"
#include "render/render_passes.h"
#include "render/scenery.h"

namespace pheagle {

class SceneRenderer {
 public:
  SceneRenderer(const GlApi& gl, const Scenery& scenery, const AircraftModel* aircraft);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Sets viewport and scissor from camera.viewport() (top-left origin, in a
  // frame frame_h_px high) and draws. The aircraft is drawn at the snapshot's
  // position and attitude when draw_aircraft. passes: RenderPass bits (the
  // scene's: sky, ground, decals, objects, aircraft). `others` are other
  // aircraft (DIS entities, formation partners), drawn with the same model
  // in every view.
  void draw(const PinholeCamera& camera, int frame_h_px, const VehicleSnapshot& s, bool draw_aircraft,
            unsigned passes = kAllPasses, std::span<const VehicleSnapshot> others = {});

  std::size_t triangle_count() const;

 private:
  const GlApi& gl_;
  const Scenery& scenery_;
  GlProgram sky_prog_, ground_prog_, object_prog_, decal_prog_;
  GlMesh sky_poly_, ground_poly_, objects_, pavement_, aircraft_;
  std::vector<std::unique_ptr<GlMesh>> runways_;
  std::vector<GLuint> runway_textures_;
  GLuint detail_tex_ = 0, field_tex_ = 0, asphalt_tex_ = 0;
  Eigen::Vector3f sun_dir_ned_;
};

}  // namespace pheagle
