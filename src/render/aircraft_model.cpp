#include "render/aircraft_model.h"

#include <tiny_obj_loader.h>

#include <algorithm>

#include "render/obj_check.h"
#include "sim/input_error.h"
#include "sim/data_dir.h"
#include "sim/input_file.h"

namespace pheagle {

AircraftModel load_aircraft_model(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;
  config.mtl_search_path = "";
  const std::string text = read_input_file(path, "aircraft model (OBJ)", kMaxModelInputBytes);
  check_obj_text(text, path);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config))
    throw InputError(SourcePlace{path, 0, 0}, "aircraft model", "a Wavefront OBJ file", reader.Error());
  const tinyobj::attrib_t& a = reader.GetAttrib();
  const std::size_t num_vertices = a.vertices.size() / 3;
  AircraftModel m;
  float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& idx = shape.mesh.indices;
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      float p[3][3];
      float c[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        const int raw = idx[i + std::size_t(k)].vertex_index;
        // check_obj_text has refused bad indices; this guards the read
        // against a disagreement with tinyobjloader's own resolution.
        if (raw < 0 || std::size_t(raw) >= num_vertices)
          throw InputError(SourcePlace{path, 0, 0}, "aircraft model face", "indices of existing vertices",
                           std::to_string(raw + 1));
        const std::size_t vi = std::size_t(raw);
        for (int j = 0; j < 3; ++j) {
          p[k][j] = a.vertices[3 * vi + std::size_t(j)];
          lo[j] = std::min(lo[j], p[k][j]);
          hi[j] = std::max(hi[j], p[k][j]);
          if (a.colors.size() >= 3 * (vi + 1)) c[j] += a.colors[3 * vi + std::size_t(j)] / 3.0f;
          else c[j] += 0.7f / 3.0f;
        }
      }
      add_triangle(m.triangles, p[0], p[1], p[2], Rgb{c[0], c[1], c[2]});
    }
  }
  if (m.triangles.empty())
    throw InputError(SourcePlace{path, 0, 0}, "aircraft model", "at least one face (f lines)", "none");
  m.length_ft = hi[0] - lo[0];
  m.span_ft = hi[1] - lo[1];
  return m;
}

std::string default_aircraft_model_path() { return (find_data_dir().path / "aircraft" / "pheagle_jet.obj").string(); }

}  // namespace pheagle
