#include "approx/mesh/mesh_append.h"

namespace meshpro {

void append_mesh(Mesh& mesh, const Mesh& addition, BuildReport* repairs) {
  if (mesh.empty()) {
    mesh = addition;
    return;
  }
  PolygonSoup soup = mesh.to_soup();
  const uint32_t offset = static_cast<uint32_t>(soup.points.size());
  const PolygonSoup more = addition.to_soup();
  soup.points.insert(soup.points.end(), more.points.begin(), more.points.end());
  soup.normals.clear();
  for (size_t f = 0; f < more.num_faces(); ++f) {
    for (uint32_t i = more.face_offsets[f]; i < more.face_offsets[f + 1]; ++i)
      soup.face_vertices.push_back(more.face_vertices[i] + offset);
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup, repairs);
}

}  // namespace meshpro
