#pragma once
// A polygon soup: what every reader produces and what the mesh is built from.
#include <cstdint>
#include <string>
#include <vector>

#include "approx/mesh/vec3.h"

namespace meshpro {

struct PolygonSoup {
  std::vector<Vec3> points;
  // Face f uses face_vertices[face_offsets[f] .. face_offsets[f+1]).
  std::vector<uint32_t> face_offsets{0};
  std::vector<uint32_t> face_vertices;
  // Per-point normals as given by the file (empty when the file has none).
  std::vector<Vec3> normals;
  // What the reader left out of a file it still read, one line each, for a warning (a face citing a
  // normal the file never defines: its vertices are kept and the file's normals dropped).
  std::vector<std::string> reading_notes;

  size_t num_faces() const { return face_offsets.size() - 1; }
  uint32_t face_size(size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
  void close_face() { face_offsets.push_back(static_cast<uint32_t>(face_vertices.size())); }
  // Adds `more`'s points after these and its faces, renumbered to them; the normals stay only when
  // both soups have them.
  void append(const PolygonSoup& more) {
    const bool both_have_normals = normals.size() == points.size() && more.normals.size() == more.points.size() &&
                                   !normals.empty() && !more.normals.empty();
    const uint32_t base = static_cast<uint32_t>(points.size());
    points.insert(points.end(), more.points.begin(), more.points.end());
    if (both_have_normals)
      normals.insert(normals.end(), more.normals.begin(), more.normals.end());
    else
      normals.clear();
    for (size_t f = 0; f < more.num_faces(); ++f) {
      for (uint32_t k = more.face_offsets[f]; k < more.face_offsets[f + 1]; ++k)
        face_vertices.push_back(base + more.face_vertices[k]);
      close_face();
    }
  }
};

}  // namespace meshpro
