#pragma once
// GLSL 330 core sources for the out-the-window scene, shaded for a
// fill-bound software rasterizer: each pixel runs either the sky or the
// ground shader (not both), at most two texture lookups per ground pixel,
// objects lit and hazed per vertex, no blending in the scene.
namespace pheagle::shaders {

// Sky and ground: two screen-space polygons, the view rectangle cut along
// the horizon (horizon_cut.h), so each pixel runs only the shader it
// needs. The vertex shader turns NDC into a NED ray (u_ray = [tan_x * right,
// tan_y * up, forward]); rays are linear in NDC, so interpolating them is
// exact. A ground pixel meets the flat earth at distance alt / sin(depression):
// the horizon is exactly the camera's eye-level line.
inline constexpr const char* kSkyGroundVs = R"(#version 330 core
layout(location = 0) in vec2 a_ndc;
uniform mat3 u_ray;
out vec3 v_ray;
void main() {
  v_ray = u_ray * vec3(a_ndc, 1.0);
  gl_Position = vec4(a_ndc, 0.0, 1.0);
}
)";

// Sky: gradient from the horizon to the zenith, a haze band just above the
// horizon, the sun as a disc with a halo (polynomials, not pow: llvmpipe
// shades every pixel of the sky with this).
inline constexpr const char* kSkyFs = R"(#version 330 core
in vec3 v_ray;
out vec4 o_color;
uniform vec3 u_zenith, u_horizon, u_haze, u_sun_dir;
uniform float u_haze_band;
void main() {
  vec3 d = normalize(v_ray);
  float elev = max(-d.z, 0.0);
  float e1 = 1.0 - elev, e2 = e1 * e1;
  vec3 sky = mix(u_zenith, u_horizon, e2 * e2 * e1);
  float s = dot(d, u_sun_dir);
  float halo = max(s - 0.9, 0.0) * 10.0;
  halo *= halo;
  sky += vec3(1.0, 0.95, 0.85) * (0.25 * halo * halo + smoothstep(0.99955, 0.99975, s));
  float band = max(1.0 - elev * 12.0, 0.0);
  sky = mix(sky, u_haze, u_haze_band * band * band);
  o_color = vec4(sky, 1.0);
}
)";

// Ground: field patchwork times grass detail, both at the nearest mip level,
// fading into haze with distance.
inline constexpr const char* kGroundFs = R"(#version 330 core
in vec3 v_ray;
out vec4 o_color;
uniform vec3 u_haze;
uniform float u_alt_ft, u_visibility_ft;
uniform vec2 u_eye_detail, u_eye_field;   // eye (north, east) modulo each tile, ft
uniform float u_detail_tile_ft, u_field_tile_ft, u_ground_light;
uniform sampler2D u_detail, u_field;
void main() {
  float t = u_alt_ft / max(v_ray.z, 1e-7);  // where eye + t * v_ray meets the ground
  vec2 p = v_ray.xy * t;
  float fog = 1.0 - exp(-length(v_ray) * t / u_visibility_ft);
  vec3 detail = texture(u_detail, (u_eye_detail + p) / u_detail_tile_ft).rgb;
  vec3 field = texture(u_field, (u_eye_field + p) / u_field_tile_ft).rgb;
  o_color = vec4(mix(field * detail * (2.0 * u_ground_light), u_haze, fog), 1.0);
}
)";

// Flat-lit objects with per-vertex color: buildings, tower, trees, hills and
// the aircraft model (u_model_rot/pos place body axes in NED; identity for
// scenery). Two-sided lighting: normals are flipped toward the eye, so mesh
// winding does not matter. Shaded per vertex: every triangle has its face
// normal at its three vertices, and the eye is on one side of its plane, so
// the lighting is the same at every pixel; the haze, 1 - exp(-d / vis) with
// vis = tens of thousands of ft, is so nearly linear across any triangle
// that interpolating it is exact to well under a grey level. The fragment
// shader only writes the color (fill is what llvmpipe pays for).
inline constexpr const char* kObjectVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
uniform mat4 u_view_proj;
uniform mat3 u_model_rot;
uniform vec3 u_model_pos;
uniform vec3 u_eye, u_sun_dir, u_haze;
uniform float u_visibility_ft;
out vec3 v_color;
void main() {
  vec3 world = u_model_rot * a_pos + u_model_pos;
  vec3 n = u_model_rot * a_normal;
  vec3 to_eye = u_eye - world;
  if (dot(n, to_eye) < 0.0) n = -n;
  float light = 0.42 + 0.62 * max(dot(n, u_sun_dir), 0.0) + 0.10 * max(-n.z, 0.0);
  float fog = 1.0 - exp(-length(to_eye) / u_visibility_ft);
  v_color = mix(a_color * light, u_haze, fog);
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)";

inline constexpr const char* kObjectFs = R"(#version 330 core
in vec3 v_color;
out vec4 o_color;
void main() { o_color = vec4(v_color, 1.0); }
)";

// Ground decals (runways, pavement): textured, lit like the ground.
inline constexpr const char* kDecalVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec2 v_uv;
void main() {
  v_world = a_pos;
  v_uv = a_uv;
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

inline constexpr const char* kDecalFs = R"(#version 330 core
in vec3 v_world;
in vec2 v_uv;
out vec4 o_color;
uniform sampler2D u_tex;
uniform vec3 u_eye, u_haze;
uniform float u_visibility_ft, u_ground_light;
void main() {
  vec3 c = texture(u_tex, v_uv).rgb * u_ground_light;
  float fog = 1.0 - exp(-length(u_eye - v_world) / u_visibility_ft);
  o_color = vec4(mix(c, u_haze, fog), 1.0);
}
)";

// 2D overlay (HUD, debug text) in viewport pixels, top-left origin.
inline constexpr const char* kOverlayVs = R"(#version 330 core
layout(location = 0) in vec2 a_px;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec2 a_uv;
uniform vec2 u_size_px;
out vec4 v_color;
out vec2 v_uv;
void main() {
  v_color = a_color;
  v_uv = a_uv;
  gl_Position = vec4(2.0 * a_px.x / u_size_px.x - 1.0, 1.0 - 2.0 * a_px.y / u_size_px.y, 0.0, 1.0);
}
)";

inline constexpr const char* kOverlayFs = R"(#version 330 core
// v_uv.x < 0: a plain quad (lines, segment glyphs); else a TrueType glyph
// whose coverage is the font atlas's alpha.
in vec4 v_color;
in vec2 v_uv;
uniform sampler2D u_font;
out vec4 o_color;
void main() {
  float coverage = v_uv.x < 0.0 ? 1.0 : texture(u_font, v_uv).a;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

}  // namespace pheagle::shaders
