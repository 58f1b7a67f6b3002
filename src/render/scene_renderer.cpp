#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "render/scene_shaders.h"
#include "render/scenery_mesh.h"
#include "render/horizon_cut.h"
#include "render/textures.h"

namespace pheagle {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kNearFt = 1.0, kFarFt = 400000.0;
constexpr float kGroundLight = 1.0f;
// Shifts the field patchwork so no hedge line runs exactly along the runway axis.
constexpr double kFieldOffsetFt = 5123.0;

void set_rgb(const GlApi& gl, GLint loc, const Rgb& c) { gl.Uniform3f(loc, c.r, c.g, c.b); }

}  // namespace

SceneRenderer::SceneRenderer(const GlApi& gl, const Scenery& scenery, const AircraftModel* aircraft)
    : gl_(gl),
      scenery_(scenery),
      sky_prog_(gl, shaders::kSkyGroundVs, shaders::kSkyFs, {"a_ndc"}, "sky"),
      ground_prog_(gl, shaders::kSkyGroundVs, shaders::kGroundFs, {"a_ndc"}, "ground"),
      object_prog_(gl, shaders::kObjectVs, shaders::kObjectFs, {"a_pos", "a_normal", "a_color"}, "objects"),
      decal_prog_(gl, shaders::kDecalVs, shaders::kDecalFs, {"a_pos", "a_uv"}, "decals"),
      sky_poly_(gl, {2}),
      ground_poly_(gl, {2}),
      objects_(gl, {3, 3, 3}),
      pavement_(gl, {3, 2}),
      aircraft_(gl, {3, 3, 3}) {
  const SceneryMesh mesh = build_scenery_mesh(scenery);
  objects_.upload(mesh.objects.data(), mesh.objects.size());
  pavement_.upload(mesh.pavement.data(), mesh.pavement.size());
  for (std::size_t i = 0; i < mesh.runways.size(); ++i) {
    runways_.push_back(std::make_unique<GlMesh>(gl, std::vector<int>{3, 2}));
    runways_.back()->upload(mesh.runways[i].data(), mesh.runways[i].size());
    const Image img = make_runway_texture(scenery.runways[i]);
    runway_textures_.push_back(make_texture(gl, img.w, img.h, img.rgba.data(), false, 4.0f));
  }
  if (aircraft != nullptr) aircraft_.upload(aircraft->triangles.data(), aircraft->triangles.size());

  const Image detail = make_grass_detail(256);
  detail_tex_ = make_texture(gl, detail.w, detail.h, detail.rgba.data(), true, 1.0f, false);
  const Image field = scenery.ground.texture_file.empty() ? make_field_patchwork(1024, 7)
                                                          : load_png(scenery.ground.texture_file);
  field_tex_ = make_texture(gl, field.w, field.h, field.rgba.data(), true, 1.0f, false);
  const Image asphalt = make_asphalt(128);
  asphalt_tex_ = make_texture(gl, asphalt.w, asphalt.h, asphalt.rgba.data(), true, 4.0f);

  const double az = scenery.sky.sun_azimuth_deg * kDegToRad, el = scenery.sky.sun_elevation_deg * kDegToRad;
  sun_dir_ned_ = Eigen::Vector3f(float(std::cos(el) * std::cos(az)), float(std::cos(el) * std::sin(az)),
                                 float(-std::sin(el)));
}

SceneRenderer::~SceneRenderer() {
  gl_.DeleteTextures(GLsizei(runway_textures_.size()), runway_textures_.data());
  const GLuint t[] = {detail_tex_, field_tex_, asphalt_tex_};
  gl_.DeleteTextures(3, t);
}

std::size_t SceneRenderer::triangle_count() const {
  std::size_t n = objects_.vertex_count() + pavement_.vertex_count() + aircraft_.vertex_count();
  for (const auto& r : runways_) n += r->vertex_count();
  return n / 3 + 1;
}

void SceneRenderer::draw(const PinholeCamera& cam, int frame_h_px, const VehicleSnapshot& s, bool draw_aircraft,
                         unsigned passes, std::span<const VehicleSnapshot> others) {
  const Viewport& vp = cam.viewport();
  const int gl_y = frame_h_px - vp.y_px - vp.h_px;
  gl_.Viewport(vp.x_px, gl_y, vp.w_px, vp.h_px);
  gl_.Scissor(vp.x_px, gl_y, vp.w_px, vp.h_px);
  gl_.Enable(GL_SCISSOR_TEST);
  const SkyParams& sky = scenery_.sky;
  const CameraPose& pose = cam.pose();
  const Eigen::Vector3d eye = pose.eye_ned_ft;
  const Eigen::Vector3f eye_f = eye.cast<float>();
  const float vis = float(sky.visibility_ft);

  // 1. Sky and ground: no depth test or write; together they cover every pixel once.
  gl_.Disable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_FALSE);
  {
    const Eigen::Matrix3d n_from_c = pose.c_from_ned.transpose();
    const double tx = 0.5 * vp.w_px / cam.focal_px(), ty = 0.5 * vp.h_px / cam.focal_px();
    Eigen::Matrix3d ray_d;
    ray_d.col(0) = tx * n_from_c.col(1);   // right
    ray_d.col(1) = -ty * n_from_c.col(2);  // up
    ray_d.col(2) = n_from_c.col(0);        // forward
    const Eigen::Matrix3f ray = ray_d.cast<float>();
    // The ray's down component is linear in NDC: ground where it is positive.
    const double ga = ray_d(2, 0), gb = ray_d(2, 1), gc = ray_d(2, 2);
    // Both halves computed with the same arithmetic: they meet without gaps
    // or double-drawn pixels. (A sky grid shaded per vertex was tried: the
    // blocks along its many triangle edges cost more than the per-pixel sky
    // arithmetic it saved, 13.1 vs 12.8 ms CPU a frame.)
    float sky_xy[18], ground_xy[18];
    const int sky_tris = clip_rect_to_half_plane(-1, -1, 1, 1, ga, gb, gc, -1.0, sky_xy);
    const int ground_tris = clip_rect_to_half_plane(-1, -1, 1, 1, ga, gb, gc, 1.0, ground_xy);
    sky_poly_.upload(sky_xy, std::size_t(3 * sky_tris), /*stream=*/true);
    ground_poly_.upload(ground_xy, std::size_t(3 * ground_tris), /*stream=*/true);

    sky_prog_.use();
    gl_.UniformMatrix3fv(sky_prog_.uniform("u_ray"), 1, GL_FALSE, ray.data());
    set_rgb(gl_, sky_prog_.uniform("u_zenith"), sky.zenith);
    set_rgb(gl_, sky_prog_.uniform("u_horizon"), sky.horizon);
    set_rgb(gl_, sky_prog_.uniform("u_haze"), sky.haze);
    gl_.Uniform3f(sky_prog_.uniform("u_sun_dir"), sun_dir_ned_.x(), sun_dir_ned_.y(), sun_dir_ned_.z());
    // The haze band above the horizon fades out as visibility grows.
    gl_.Uniform1f(sky_prog_.uniform("u_haze_band"), float(std::clamp(30000.0 / sky.visibility_ft, 0.0, 0.9)));
    if (passes & kPassSky) sky_poly_.draw();

    ground_prog_.use();
    gl_.UniformMatrix3fv(ground_prog_.uniform("u_ray"), 1, GL_FALSE, ray.data());
    set_rgb(gl_, ground_prog_.uniform("u_haze"), sky.haze);
    gl_.Uniform1f(ground_prog_.uniform("u_alt_ft"), float(std::max(-eye.z(), 0.5)));
    gl_.Uniform1f(ground_prog_.uniform("u_visibility_ft"), vis);
    const double dt = scenery_.ground.detail_tile_ft, ft = scenery_.ground.field_tile_ft;
    // Eye position modulo each tile, in double: float could not hold north_ft
    // to a fraction of a texel far from the origin.
    gl_.Uniform2f(ground_prog_.uniform("u_eye_detail"), float(std::fmod(eye.x(), dt)), float(std::fmod(eye.y(), dt)));
    gl_.Uniform2f(ground_prog_.uniform("u_eye_field"), float(std::fmod(eye.x() + kFieldOffsetFt, ft)),
                  float(std::fmod(eye.y() + kFieldOffsetFt, ft)));
    gl_.Uniform1f(ground_prog_.uniform("u_detail_tile_ft"), float(dt));
    gl_.Uniform1f(ground_prog_.uniform("u_field_tile_ft"), float(ft));
    gl_.Uniform1f(ground_prog_.uniform("u_ground_light"), kGroundLight);
    gl_.Uniform1i(ground_prog_.uniform("u_detail"), 0);
    gl_.Uniform1i(ground_prog_.uniform("u_field"), 1);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, detail_tex_);
    gl_.ActiveTexture(GL_TEXTURE1);
    gl_.BindTexture(GL_TEXTURE_2D, field_tex_);
    // One polygon, not a grid with per-vertex texture coordinates: that
    // was tried too, 17 vs 14 ms CPU a frame, for the same reason.
    if (passes & kPassGround) ground_poly_.draw();
    gl_.ActiveTexture(GL_TEXTURE0);
  }

  const Eigen::Matrix4f view_proj = cam.gl_view_projection(kNearFt, kFarFt);
  // 2. Decals, painter's order: pavement, then runways over it.
  decal_prog_.use();
  gl_.UniformMatrix4fv(decal_prog_.uniform("u_view_proj"), 1, GL_FALSE, view_proj.data());
  gl_.Uniform3f(decal_prog_.uniform("u_eye"), eye_f.x(), eye_f.y(), eye_f.z());
  set_rgb(gl_, decal_prog_.uniform("u_haze"), sky.haze);
  gl_.Uniform1f(decal_prog_.uniform("u_visibility_ft"), vis);
  gl_.Uniform1f(decal_prog_.uniform("u_ground_light"), kGroundLight);
  gl_.Uniform1i(decal_prog_.uniform("u_tex"), 0);
  gl_.BindTexture(GL_TEXTURE_2D, asphalt_tex_);
  if (passes & kPassDecals) {
    pavement_.draw();
    for (std::size_t i = 0; i < runways_.size(); ++i) {
      gl_.BindTexture(GL_TEXTURE_2D, runway_textures_[i]);
      runways_[i]->draw();
    }
  }

  // 3. Objects with depth.
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_TRUE);
  gl_.DepthFunc(GL_LESS);
  object_prog_.use();
  gl_.UniformMatrix4fv(object_prog_.uniform("u_view_proj"), 1, GL_FALSE, view_proj.data());
  gl_.Uniform3f(object_prog_.uniform("u_eye"), eye_f.x(), eye_f.y(), eye_f.z());
  gl_.Uniform3f(object_prog_.uniform("u_sun_dir"), sun_dir_ned_.x(), sun_dir_ned_.y(), sun_dir_ned_.z());
  set_rgb(gl_, object_prog_.uniform("u_haze"), sky.haze);
  gl_.Uniform1f(object_prog_.uniform("u_visibility_ft"), vis);
  const Eigen::Matrix3f identity = Eigen::Matrix3f::Identity();
  gl_.UniformMatrix3fv(object_prog_.uniform("u_model_rot"), 1, GL_FALSE, identity.data());
  gl_.Uniform3f(object_prog_.uniform("u_model_pos"), 0, 0, 0);
  if (passes & kPassObjects) objects_.draw();
  auto draw_model_at = [&](const VehicleSnapshot& v) {
    const Eigen::Matrix3f ned_from_body = body_from_ned(v.phi_rad, v.theta_rad, v.psi_rad).transpose().cast<float>();
    gl_.UniformMatrix3fv(object_prog_.uniform("u_model_rot"), 1, GL_FALSE, ned_from_body.data());
    gl_.Uniform3f(object_prog_.uniform("u_model_pos"), float(v.north_ft), float(v.east_ft), float(-v.alt_ft));
    aircraft_.draw();
  };
  if ((passes & kPassAircraft) && aircraft_.vertex_count() > 0) {
    if (draw_aircraft) draw_model_at(s);
    for (const VehicleSnapshot& o : others) draw_model_at(o);
  }
  gl_.Disable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_FALSE);
}

}  // namespace pheagle
