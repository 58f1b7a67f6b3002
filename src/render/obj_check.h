#pragma once
// Validation of a Wavefront OBJ text before tinyobjloader reads it:
// tinyobjloader only warns about a face index past the vertex list, and the
// loader would then read outside the vertex array (issue 12, item 2).
//
// Checked, with the file, line and column of the first problem:
//   - every "f" element v, v/vt, v//vn or v/vt/vn has integer indices,
//     none 0, a positive one at most the number of v (vt, vn) lines in the
//     file, a negative (relative) one at most the number defined so far;
//   - a face has 3 to kMaxObjFaceVertices vertices;
//   - every "v" has finite coordinates within kMaxObjCoordinate_ft;
//   - at most kMaxObjVertices vertices and kMaxObjFaces faces.
#include <cstddef>
#include <string>
#include <string_view>

namespace pheagle {

inline constexpr std::size_t kMaxObjVertices = 1'000'000;
inline constexpr std::size_t kMaxObjFaces = 1'000'000;
inline constexpr std::size_t kMaxObjFaceVertices = 64;
inline constexpr double kMaxObjCoordinate_ft = 10'000.0;

// Throws InputError naming file:line:col.
void check_obj_text(std::string_view text, const std::string& file);

}  // namespace pheagle
