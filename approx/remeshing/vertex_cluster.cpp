#include "approx/remeshing/vertex_cluster.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"
#include "approx/mesh/grid_cells.h"

namespace meshpro {

void cluster_vertices(Mesh& mesh, const Vec3& spacing, BuildReport* report) {
  for (int i = 0; i < 3; ++i)
    if (!(spacing[i] > 0) || !std::isfinite(spacing[i]))
      throw std::invalid_argument("vertex clustering: every grid spacing must be positive and finite");
  const BoundingBox box = bounding_box(mesh);
  if (box.empty) return;
  std::unordered_map<GridCell, uint32_t, GridCellHash> cell_vertex;
  std::vector<uint32_t> remap(mesh.num_vertices());
  std::vector<Vec3> sums;
  std::vector<uint32_t> counts;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    const GridCell cell = grid_cell(mesh.position(v) - box.min, spacing);
    const auto [it, inserted] = cell_vertex.emplace(cell, static_cast<uint32_t>(sums.size()));
    if (inserted) sums.push_back({}), counts.push_back(0);
    remap[v] = it->second;
    sums[it->second] += mesh.position(v);
    ++counts[it->second];
  }
  PolygonSoup soup;
  soup.points.resize(sums.size());
  for (size_t c = 0; c < sums.size(); ++c) soup.points[c] = sums[c] / static_cast<double>(counts[c]);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(remap[mesh.to_vertex(h)]); });
    soup.close_face();
  }
  mesh = Mesh::from_soup(soup, report);
}

}  // namespace meshpro
