#include "approx/mesh/mesh_append.h"

namespace meshpro {

void append_mesh(Mesh& mesh, const Mesh& addition, BuildReport* repairs) {
  if (mesh.empty()) {
    mesh = addition;
    return;
  }
  PolygonSoup soup = mesh.to_soup();
  soup.append(addition.to_soup());
  soup.normals.clear();
  mesh = Mesh::from_soup(soup, repairs);
}

}  // namespace meshpro
